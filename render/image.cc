#include "cdsp/render/image.h"

#include <png.h>

#include <cstring>

#include "cdsp/core/errors.h"

namespace cdsp {
namespace {

void AppendBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), size);
}

void Flush(png_structp) {}

struct Reader {
  const std::string* bytes;
  std::size_t offset;
};

void ReadBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* reader = static_cast<Reader*>(png_get_io_ptr(png));
  if (reader->offset + size > reader->bytes->size())
    png_error(png, "truncated PNG");
  std::memcpy(data, reader->bytes->data() + reader->offset, size);
  reader->offset += size;
}

}  // namespace

std::string EncodePng(const RgbImage& image) {
  std::string out;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw Error("PNG encoder: out of memory");
  }
  // libpng reports errors by longjmp; nothing here owns resources that a
  // jump would leak but libpng's own structures, freed below.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("PNG encoder failed");
  }
  png_set_write_fn(png, &out, AppendBytes, Flush);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(
      png, 9);  // small files for documentation; encoding time is negligible
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(
        png, const_cast<png_bytep>(image.pixels.data() + 3 * y * image.width));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

RgbImage DecodePng(const std::string& bytes) {
  if (bytes.size() < 8 ||
      png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw Error("not a PNG image");
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw Error("PNG decoder: out of memory");
  }
  RgbImage image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error("corrupt PNG image");
  }
  Reader reader{&bytes, 0};
  png_set_read_fn(png, &reader, ReadBytes);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 8 ||
      (png_get_color_type(png, info) != PNG_COLOR_TYPE_RGB &&
       png_get_color_type(png, info) != PNG_COLOR_TYPE_RGBA)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error("only 8-bit RGB and RGBA PNG images are read");
  }
  png_set_strip_alpha(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.pixels.resize(3 * static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    png_read_row(png, image.pixels.data() + 3 * y * image.width, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace cdsp
