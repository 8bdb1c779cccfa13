#ifndef CDSP_RENDER_IMAGE_H_
#define CDSP_RENDER_IMAGE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace cdsp {

/// An 8-bit RGB image, rows top to bottom.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< 3 × width × height

  const std::uint8_t* pixel(int x, int y) const {
    return &pixels[3 * (y * width + x)];
  }
};

/// The image encoded as a PNG file (libpng). Throws cdsp::Error if the
/// encoder fails.
std::string EncodePng(const RgbImage& image);

/// Decodes a PNG (8-bit RGB or RGBA) into an image; alpha is dropped.
/// Throws cdsp::Error on anything else or on corrupt data.
RgbImage DecodePng(const std::string& bytes);

}  // namespace cdsp

#endif  // CDSP_RENDER_IMAGE_H_
