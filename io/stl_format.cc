// STL: ASCII and binary triangle soups.
#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>

#include "cdsp/core/mesh_geometry.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_formats.h"
#include "cdsp/io/text_scanner.h"

namespace cdsp::internal {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 80 + 4;
constexpr std::size_t kBinaryTriangleBytes = 50;

// STL repeats each corner per face. Corners whose coordinates are
// bit-identical (after folding −0 into +0) become one vertex, numbered in
// order of first appearance.
class VertexWelder {
 public:
  explicit VertexWelder(PolygonSoup& soup) : soup_(soup) {}
  int Add(double x, double y, double z) {
    Key key{{Bits(x), Bits(y), Bits(z)}};
    auto [it, inserted] = index_.emplace(key, static_cast<int>(index_.size()));
    if (inserted) soup_.positions.insert(soup_.positions.end(), {x, y, z});
    return it->second;
  }

 private:
  struct Key {
    std::uint64_t bits[3];
    bool operator==(const Key& o) const {
      return bits[0] == o.bits[0] && bits[1] == o.bits[1] &&
             bits[2] == o.bits[2];
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.bits[0] * 0x9E3779B97F4A7C15ull;
      h ^= k.bits[1] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h ^= k.bits[2] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };
  static std::uint64_t Bits(double value) {
    if (value == 0) value = 0;  // −0 and +0 are the same point
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
  }

  PolygonSoup& soup_;
  std::unordered_map<Key, int, KeyHash> index_;
};

PolygonSoup ParseBinaryStl(std::string_view data) {
  PolygonSoup soup;
  VertexWelder welder(soup);
  const std::size_t count =
      (data.size() - kBinaryHeaderBytes) / kBinaryTriangleBytes;
  for (std::size_t t = 0; t < count; ++t) {
    // 12 bytes normal, 3 × 12 bytes corners, 2 bytes attribute.
    const char* corner =
        data.data() + kBinaryHeaderBytes + t * kBinaryTriangleBytes + 12;
    for (int c = 0; c < 3; ++c, corner += 12) {
      float xyz[3];
      std::memcpy(xyz, corner, sizeof xyz);
      soup.face_indices.push_back(welder.Add(xyz[0], xyz[1], xyz[2]));
    }
    soup.EndFace(0);
  }
  return soup;
}

PolygonSoup ParseAsciiStl(const std::string& path, std::string_view text) {
  PolygonSoup soup;
  VertexWelder welder(soup);
  TextScanner scanner(text);
  bool in_facet = false;
  int facet_line = 0;
  std::string_view token;
  while (scanner.NextContentLine(0)) {
    scanner.NextToken(&token);
    if (token == "facet") {
      in_facet = true;
      facet_line = scanner.line_number();
    } else if (token == "vertex") {
      if (!in_facet) {
        throw MeshParseError(path, scanner.line_number(),
                             "'vertex' outside a facet");
      }
      double xyz[3];
      for (double& value : xyz) {
        if (!scanner.NextToken(&token) || !ParseNumber(token, &value)) {
          throw MeshParseError(path, scanner.line_number(),
                               "expected three coordinates after 'vertex'");
        }
      }
      soup.face_indices.push_back(welder.Add(xyz[0], xyz[1], xyz[2]));
    } else if (token == "endfacet") {
      if (!in_facet) {
        throw MeshParseError(path, scanner.line_number(),
                             "'endfacet' without 'facet'");
      }
      in_facet = false;
      soup.EndFace(facet_line);
    } else if (token != "solid" && token != "outer" && token != "endloop" &&
               token != "endsolid") {
      throw MeshParseError(path, scanner.line_number(),
                           "unexpected '" + std::string(token) + "'");
    }
  }
  if (in_facet) {
    throw MeshParseError(path, facet_line, "the facet is not closed");
  }
  return soup;
}

}  // namespace

PolygonSoup ParseStl(const std::string& path, std::string_view data) {
  // A binary file's size is fixed by its triangle count; some binary files
  // start with "solid" too, so the size decides first.
  if (data.size() >= kBinaryHeaderBytes) {
    std::uint32_t count;
    std::memcpy(&count, data.data() + 80, sizeof count);
    if (data.size() ==
        kBinaryHeaderBytes + std::size_t{count} * kBinaryTriangleBytes) {
      return ParseBinaryStl(data);
    }
  }
  const std::size_t first = data.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || data.substr(first, 5) != "solid") {
    throw MeshParseError(path, 0,
                         "neither ASCII STL (no 'solid') nor binary STL (the "
                         "size does not match the triangle count)");
  }
  return ParseAsciiStl(path, data);
}

void FormatStl(const Mesh& mesh, bool binary, std::string& out) {
  auto normal = [&](int f) {
    const Eigen::Vector3d n = FaceAreaVector(mesh, f);
    const double length = n.norm();
    return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  };
  if (binary) {
    std::string header = "binary STL";
    header.resize(80, ' ');
    out += header;
    const auto count = static_cast<std::uint32_t>(mesh.num_faces());
    out.append(reinterpret_cast<const char*>(&count), sizeof count);
    for (int f = 0; f < mesh.num_faces(); ++f) {
      const auto& face = mesh.faces[f];
      float values[12];
      const Eigen::Vector3d n = normal(f);
      for (int k = 0; k < 3; ++k) values[k] = static_cast<float>(n[k]);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
          values[3 + 3 * c + k] =
              static_cast<float>(mesh.positions[3 * face[c] + k]);
      out.append(reinterpret_cast<const char*>(values), sizeof values);
      out.append(2, '\0');
    }
    return;
  }
  out += "solid cdsp\n";
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& face = mesh.faces[f];
    out += "facet normal ";
    AppendNumbers(normal(f).data(), 3, out);
    out += "\n outer loop\n";
    for (int c = 0; c < 3; ++c) {
      out += "  vertex ";
      AppendNumbers(&mesh.positions[3 * face[c]], 3, out);
      out += '\n';
    }
    out += " endloop\nendfacet\n";
  }
  out += "endsolid cdsp\n";
}

}  // namespace cdsp::internal
