// PLY (Turk's polygon file format): ASCII, binary little- and big-endian.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_formats.h"
#include "cdsp/io/text_scanner.h"

namespace cdsp::internal {
namespace {

enum class PlyType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kFloat32,
  kFloat64
};

bool PlyTypeFromName(std::string_view name, PlyType* type) {
  struct Entry {
    const char* a;
    const char* b;
    PlyType type;
  };
  static const Entry kTypes[] = {{"char", "int8", PlyType::kInt8},
                                 {"uchar", "uint8", PlyType::kUint8},
                                 {"short", "int16", PlyType::kInt16},
                                 {"ushort", "uint16", PlyType::kUint16},
                                 {"int", "int32", PlyType::kInt32},
                                 {"uint", "uint32", PlyType::kUint32},
                                 {"float", "float32", PlyType::kFloat32},
                                 {"double", "float64", PlyType::kFloat64}};
  for (const auto& entry : kTypes) {
    if (name == entry.a || name == entry.b) {
      *type = entry.type;
      return true;
    }
  }
  return false;
}

int PlyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyEncoding { kAscii, kLittleEndian, kBigEndian };

bool HostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// Reads the values of the body one at a time, in either encoding.
class PlyBodyReader {
 public:
  PlyBodyReader(const std::string& path, std::string_view data,
                std::size_t body, PlyEncoding encoding, int header_lines)
      : path_(path),
        encoding_(encoding),
        scanner_(data.substr(body)),
        header_lines_(header_lines),
        data_(data),
        offset_(body),
        swap_(encoding != PlyEncoding::kAscii &&
              (encoding == PlyEncoding::kLittleEndian) !=
                  HostIsLittleEndian()) {}

  // `element` and `item` say what is being read, for the error message.
  double Read(PlyType type, const std::string& element, long long item) {
    return encoding_ == PlyEncoding::kAscii ? ReadText(type, element, item)
                                            : ReadBinary(type, element, item);
  }

  // Text: the rest of an element's line is ignored.
  void EndItem() {
    if (encoding_ == PlyEncoding::kAscii) pending_line_ = false;
  }

  int line() const {
    return encoding_ == PlyEncoding::kAscii
               ? header_lines_ + scanner_.line_number()
               : 0;
  }

 private:
  static std::string Context(const std::string& element, long long item) {
    return "element '" + element + "' " + std::to_string(item);
  }

  double ReadText(PlyType type, const std::string& element, long long item) {
    std::string_view token;
    while (!pending_line_ || !scanner_.NextToken(&token)) {
      if (!scanner_.NextContentLine(0)) {
        throw MeshParseError(path_, line(),
                             "the file ends in " + Context(element, item));
      }
      pending_line_ = true;
    }
    double value;
    if (type == PlyType::kFloat32 || type == PlyType::kFloat64) {
      if (ParseNumber(token, &value)) return value;
    } else {
      long long integer;
      if (ParseNumber(token, &integer)) return static_cast<double>(integer);
    }
    throw MeshParseError(
        path_, line(),
        "bad number '" + std::string(token) + "' in " + Context(element, item));
  }

  double ReadBinary(PlyType type, const std::string& element, long long item) {
    const int size = PlyTypeSize(type);
    if (offset_ + size > data_.size()) {
      throw MeshParseError(path_, 0,
                           "the file ends in " + Context(element, item));
    }
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + offset_, size);
    offset_ += size;
    if (swap_) std::reverse(bytes, bytes + size);
    switch (type) {
      case PlyType::kInt8:
        return Decode<std::int8_t>(bytes);
      case PlyType::kUint8:
        return Decode<std::uint8_t>(bytes);
      case PlyType::kInt16:
        return Decode<std::int16_t>(bytes);
      case PlyType::kUint16:
        return Decode<std::uint16_t>(bytes);
      case PlyType::kInt32:
        return Decode<std::int32_t>(bytes);
      case PlyType::kUint32:
        return Decode<std::uint32_t>(bytes);
      case PlyType::kFloat32:
        return Decode<float>(bytes);
      case PlyType::kFloat64:
        return Decode<double>(bytes);
    }
    return 0;
  }

  template <typename T>
  static double Decode(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
  }

  const std::string& path_;
  PlyEncoding encoding_;
  TextScanner scanner_;
  int header_lines_;
  bool pending_line_ = false;
  std::string_view data_;
  std::size_t offset_;
  bool swap_;
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // byte offset of the first byte after end_header
  int lines = 0;
};

PlyHeader ParsePlyHeader(const std::string& path, std::string_view data) {
  PlyHeader header;
  TextScanner scanner(data);
  std::string_view token;
  if (!scanner.NextLine() || !scanner.NextToken(&token) || token != "ply") {
    throw MeshParseError(path, 1, "expected the header 'ply'");
  }
  bool have_format = false;
  auto fail = [&](const std::string& message) {
    throw MeshParseError(path, scanner.line_number(), message);
  };
  while (true) {
    if (!scanner.NextLine()) fail("the header has no 'end_header'");
    if (!scanner.NextToken(&token)) continue;
    if (token == "end_header") break;
    if (token == "comment" || token == "obj_info") continue;
    if (token == "format") {
      std::string_view encoding;
      scanner.NextToken(&encoding);
      if (encoding == "ascii") {
        header.encoding = PlyEncoding::kAscii;
      } else if (encoding == "binary_little_endian") {
        header.encoding = PlyEncoding::kLittleEndian;
      } else if (encoding == "binary_big_endian") {
        header.encoding = PlyEncoding::kBigEndian;
      } else {
        fail("unknown PLY format '" + std::string(encoding) + "'");
      }
      have_format = true;
    } else if (token == "element") {
      PlyElement element;
      std::string_view name, count;
      if (!scanner.NextToken(&name) || !scanner.NextToken(&count) ||
          !ParseNumber(count, &element.count) || element.count < 0 ||
          element.count > INT32_MAX / 3) {
        fail("expected 'element NAME COUNT'");
      }
      element.name = std::string(name);
      header.elements.push_back(element);
    } else if (token == "property") {
      if (header.elements.empty()) fail("a property before any element");
      PlyProperty property;
      std::string_view type, name;
      if (!scanner.NextToken(&type)) fail("expected a property type");
      if (type == "list") {
        std::string_view count_type;
        property.is_list = true;
        if (!scanner.NextToken(&count_type) ||
            !PlyTypeFromName(count_type, &property.count_type) ||
            !scanner.NextToken(&type)) {
          fail("expected 'property list COUNT_TYPE TYPE NAME'");
        }
      }
      if (!PlyTypeFromName(type, &property.type)) {
        fail("unknown property type '" + std::string(type) + "'");
      }
      if (!scanner.NextToken(&name)) fail("the property has no name");
      property.name = std::string(name);
      header.elements.back().properties.push_back(property);
    } else {
      fail("unknown header line '" + std::string(token) + "'");
    }
  }
  if (!have_format) fail("the header has no 'format' line");
  // A file that ends with "end_header" and no newline has an empty body.
  header.body = std::min(scanner.position(), data.size());
  header.lines = scanner.line_number();
  return header;
}

int FindProperty(const PlyElement& element, std::string_view name) {
  for (std::size_t i = 0; i < element.properties.size(); ++i) {
    if (element.properties[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

namespace {

// Refuses counts the file cannot hold before allocating for them: each item
// takes at least its fixed-size values (binary) or two characters per value
// (text).
void CheckCounts(const std::string& path, const PlyHeader& header,
                 std::string_view data) {
  std::size_t least_bytes = 0;
  for (const PlyElement& element : header.elements) {
    std::size_t item_bytes = 0;
    for (const PlyProperty& property : element.properties) {
      item_bytes += header.encoding == PlyEncoding::kAscii
                        ? 2
                        : PlyTypeSize(property.is_list ? property.count_type
                                                       : property.type);
    }
    least_bytes += item_bytes * static_cast<std::size_t>(element.count);
    if (least_bytes > data.size() - header.body) {
      throw MeshParseError(path, 0,
                           "the header announces " +
                               std::to_string(element.count) +
                               " items of element '" + element.name +
                               "', more than the file can hold");
    }
  }
}

// Where each property of an element goes: a coordinate, a color channel, a
// scalar attribute, the face's index list, or nowhere (-1).
struct PropertyTargets {
  std::vector<int> coordinate, channel, scalar;
  int face_list = -1;
};

// The vertex element's targets; makes room in `soup` for its values.
PropertyTargets VertexTargets(const std::string& path,
                              const PlyElement& element, PolygonSoup& soup) {
  const std::size_t count = element.properties.size();
  PropertyTargets t{std::vector<int>(count, -1), std::vector<int>(count, -1),
                    std::vector<int>(count, -1)};
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const int p = FindProperty(element, names[k]);
    if (p < 0 || element.properties[p].is_list) {
      throw MeshParseError(
          path, 0,
          std::string("the vertex element has no '") + names[k] + "' property");
    }
    t.coordinate[p] = k;
  }
  const char* channels[3] = {"red", "green", "blue"};
  bool has_color = true;
  for (int k = 0; k < 3; ++k)
    has_color &= FindProperty(element, channels[k]) >= 0;
  for (std::size_t p = 0; p < count; ++p) {
    const PlyProperty& property = element.properties[p];
    if (property.is_list || t.coordinate[p] >= 0) continue;
    for (int k = 0; k < 3 && has_color; ++k)
      if (property.name == channels[k]) t.channel[p] = k;
    if (t.channel[p] >= 0) continue;
    t.scalar[p] = static_cast<int>(soup.attributes.scalars.size());
    soup.attributes.scalars.push_back({property.name, {}});
    soup.attributes.scalars.back().values.reserve(element.count);
  }
  if (has_color) soup.attributes.colors.resize(element.count);
  soup.positions.resize(3 * element.count);
  return t;
}

int FaceList(const std::string& path, const PlyElement& element) {
  int list = FindProperty(element, "vertex_indices");
  if (list < 0) list = FindProperty(element, "vertex_index");
  if (list < 0 || !element.properties[list].is_list)
    throw MeshParseError(path, 0,
                         "the face element has no 'vertex_indices' list");
  return list;
}

// One list property of item `item`; a face's index list goes to `soup`.
void ReadList(const std::string& path, PlyBodyReader& reader,
              const PlyElement& element, const PlyProperty& property,
              long long item, bool face_list, PolygonSoup& soup) {
  const double count = reader.Read(property.count_type, element.name, item);
  // Not `count < 0 || count > 1e6`: a NaN passes that test.
  if (!(count >= 0 && count <= 1e6) || count != std::floor(count)) {
    throw MeshParseError(path, reader.line(),
                         "bad list length in element '" + element.name + "' " +
                             std::to_string(item));
  }
  for (int k = 0; k < static_cast<int>(count); ++k) {
    const double value = reader.Read(property.type, element.name, item);
    if (!face_list) continue;
    if (!(std::abs(value) <= INT32_MAX) || value != std::floor(value)) {
      throw MeshParseError(path, reader.line(),
                           "face " + std::to_string(item) +
                               " has a vertex index that is not an integer");
    }
    soup.face_indices.push_back(static_cast<int>(value));
  }
}

// A value of a vertex's property `p`, where `t` says it goes.
void StoreVertexValue(const PropertyTargets& t, const PlyProperty& property,
                      std::size_t p, long long item, double value,
                      PolygonSoup& soup) {
  if (t.coordinate[p] >= 0) {
    soup.positions[3 * item + t.coordinate[p]] = value;
  } else if (t.channel[p] >= 0) {
    // Float channels are in [0, 1], integer ones in [0, 255].
    const bool unit = property.type == PlyType::kFloat32 ||
                      property.type == PlyType::kFloat64;
    const double scaled = unit ? value * 255.0 : value;
    soup.attributes.colors[item][t.channel[p]] =
        static_cast<std::uint8_t>(std::clamp(std::lround(scaled), 0L, 255L));
  } else if (t.scalar[p] >= 0) {
    soup.attributes.scalars[t.scalar[p]].values.push_back(value);
  }
}

void ReadElement(const std::string& path, PlyBodyReader& reader,
                 const PlyElement& element, const PropertyTargets& t,
                 bool is_vertex, bool is_face, PolygonSoup& soup) {
  for (long long item = 0; item < element.count; ++item) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (property.is_list) {
        ReadList(path, reader, element, property, item,
                 static_cast<int>(p) == t.face_list, soup);
        continue;
      }
      const double value = reader.Read(property.type, element.name, item);
      if (is_vertex) StoreVertexValue(t, property, p, item, value, soup);
    }
    reader.EndItem();
    if (is_face) soup.EndFace(reader.line());
  }
}

}  // namespace

PolygonSoup ParsePly(const std::string& path, std::string_view data) {
  const PlyHeader header = ParsePlyHeader(path, data);
  PlyBodyReader reader(path, data, header.body, header.encoding, header.lines);
  CheckCounts(path, header, data);
  PolygonSoup soup;
  bool have_vertices = false;
  for (const PlyElement& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    const bool is_face = element.name == "face";
    if (element.name == "tristrips" && element.count > 0) {
      throw MeshParseError(path, 0,
                           "triangle strips ('tristrips') are not supported; "
                           "convert them to a 'face' element");
    }
    PropertyTargets targets;
    if (is_vertex) {
      have_vertices = true;
      targets = VertexTargets(path, element, soup);
    }
    if (is_face) {
      targets.face_list = FaceList(path, element);
      soup.face_indices.reserve(
          std::min<std::size_t>(3 * element.count, data.size()));
    }
    ReadElement(path, reader, element, targets, is_vertex, is_face, soup);
  }
  if (!have_vertices) {
    throw MeshParseError(path, 0, "the file has no 'vertex' element");
  }
  return soup;
}

namespace {

template <typename T>
void AppendLittleEndian(T value, std::string& out) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (!HostIsLittleEndian()) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

void FormatPly(const Mesh& mesh, const VertexAttributes* attributes,
               bool binary, std::string& out) {
  const bool colors = attributes != nullptr && !attributes->colors.empty();
  out += "ply\n";
  out += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  out += "element vertex " + std::to_string(mesh.num_vertices()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (colors)
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (attributes != nullptr) {
    for (const auto& scalar : attributes->scalars)
      out += "property double " + scalar.name + "\n";
  }
  out += "element face " + std::to_string(mesh.num_faces()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";

  static const std::vector<ScalarProperty> kNoScalars;
  const auto& scalars =
      attributes != nullptr ? attributes->scalars : kNoScalars;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (binary) {
      for (int k = 0; k < 3; ++k)
        AppendLittleEndian(mesh.positions[3 * v + k], out);
      if (colors)
        for (std::uint8_t channel : attributes->colors[v])
          out += static_cast<char>(channel);
      for (const auto& scalar : scalars)
        AppendLittleEndian(scalar.values[v], out);
    } else {
      AppendNumbers(&mesh.positions[3 * v], 3, out);
      if (colors) {
        for (std::uint8_t channel : attributes->colors[v]) {
          out += ' ';
          AppendNumber(static_cast<long long>(channel), out);
        }
      }
      for (const auto& scalar : scalars) {
        out += ' ';
        AppendNumber(scalar.values[v], out);
      }
      out += '\n';
    }
  }
  for (const auto& face : mesh.faces) {
    if (binary) {
      out += static_cast<char>(3);
      for (int index : face)
        AppendLittleEndian(static_cast<std::int32_t>(index), out);
    } else {
      out += "3 ";
      AppendIndices(face, 0, out);
      out += '\n';
    }
  }
}

}  // namespace cdsp::internal
