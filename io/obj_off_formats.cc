// OBJ and OFF: the two line-oriented text formats.
#include <algorithm>
#include <cstdint>
#include <string>

#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_formats.h"
#include "cdsp/io/text_scanner.h"

namespace cdsp::internal {
namespace {

// Reads three coordinates from the scanner's current line.
void ReadPosition(const std::string& path, TextScanner& scanner,
                  PolygonSoup& soup) {
  for (int k = 0; k < 3; ++k) {
    std::string_view token;
    double value;
    if (!scanner.NextToken(&token) || !ParseNumber(token, &value)) {
      throw MeshParseError(path, scanner.line_number(),
                           "expected three coordinates");
    }
    soup.positions.push_back(value);
  }
}

}  // namespace

PolygonSoup ParseObj(const std::string& path, std::string_view text) {
  PolygonSoup soup;
  TextScanner scanner(text);
  while (scanner.NextContentLine('#')) {
    std::string_view keyword;
    scanner.NextToken(&keyword);
    if (keyword == "v") {
      ReadPosition(path, scanner, soup);
    } else if (keyword == "f") {
      const long long defined =
          static_cast<long long>(soup.positions.size() / 3);
      std::string_view token;
      while (scanner.NextToken(&token)) {
        // "i", "i/t", "i//n" or "i/t/n": only the position index matters.
        const std::string_view position = token.substr(0, token.find('/'));
        long long index;
        if (!ParseNumber(position, &index) || index == 0) {
          throw MeshParseError(path, scanner.line_number(),
                               "bad face index '" + std::string(token) +
                                   "' (OBJ indices start at 1; negative ones "
                                   "count back from the last vertex)");
        }
        // Negative indices are relative to the vertices defined so far.
        const long long zero_based = index > 0 ? index - 1 : defined + index;
        soup.face_indices.push_back(zero_based > INT32_MAX ||
                                            zero_based < INT32_MIN
                                        ? -1
                                        : static_cast<int>(zero_based));
      }
      soup.EndFace(scanner.line_number());
    }
    // Texture coordinates, normals, groups, materials, ... carry nothing
    // cdsp uses.
  }
  return soup;
}

namespace {

// The header line and the vertex and face counts (the edge count, if any,
// is not used).
std::pair<long long, long long> ReadOffHeader(const std::string& path,
                                              TextScanner& scanner) {
  if (!scanner.NextContentLine('#')) {
    throw MeshParseError(path, 0, "the file is empty");
  }
  std::string_view header;
  scanner.NextToken(&header);
  // OFF, with optional prefixes ST (texture), C (color), N (normal): the
  // position always comes first on a vertex line.
  if (header.size() < 3 || header.substr(header.size() - 3) != "OFF" ||
      header.find_first_of("0123456789") != std::string_view::npos) {
    throw MeshParseError(
        path, scanner.line_number(),
        "expected the header 'OFF', found '" + std::string(header) + "'");
  }
  std::string_view token;
  long long counts[3] = {0, 0, 0};
  int num_counts = 0;
  auto read_counts = [&] {
    while (num_counts < 3 && scanner.NextToken(&token)) {
      if (token == "BINARY") {
        throw MeshParseError(path, scanner.line_number(),
                             "binary OFF is not supported");
      }
      if (!ParseNumber(token, &counts[num_counts]) || counts[num_counts] < 0) {
        throw MeshParseError(path, scanner.line_number(),
                             "expected vertex, face and edge counts, found '" +
                                 std::string(token) + "'");
      }
      ++num_counts;
    }
  };
  read_counts();
  if (num_counts == 0) {
    if (!scanner.NextContentLine('#')) {
      throw MeshParseError(path, scanner.line_number(),
                           "the file ends before the vertex and face counts");
    }
    read_counts();
  }
  if (num_counts < 2) {
    throw MeshParseError(path, scanner.line_number(),
                         "expected vertex and face counts");
  }
  if (counts[0] > INT32_MAX / 3 || counts[1] > INT32_MAX / 3) {
    throw MeshParseError(path, scanner.line_number(),
                         "the counts are too large");
  }
  return {counts[0], counts[1]};
}

// Face f's line: its vertex count, then that many indices (the rest of the
// line may hold a face color).
void ReadOffFace(const std::string& path, TextScanner& scanner, long long f,
                 PolygonSoup& soup) {
  std::string_view token;
  long long size;
  if (!scanner.NextToken(&token) || !ParseNumber(token, &size) || size < 0) {
    throw MeshParseError(
        path, scanner.line_number(),
        "expected the vertex count of face " + std::to_string(f));
  }
  for (long long k = 0; k < size; ++k) {
    long long index;
    if (!scanner.NextToken(&token) || !ParseNumber(token, &index)) {
      throw MeshParseError(path, scanner.line_number(),
                           "face " + std::to_string(f) + " should list " +
                               std::to_string(size) + " vertex indices");
    }
    soup.face_indices.push_back(
        index > INT32_MAX || index < INT32_MIN ? -1 : static_cast<int>(index));
  }
  soup.EndFace(scanner.line_number());
}

}  // namespace

PolygonSoup ParseOff(const std::string& path, std::string_view text) {
  PolygonSoup soup;
  TextScanner scanner(text);
  const auto [num_vertices, num_faces] = ReadOffHeader(path, scanner);
  // Reserve no more than the text could hold, whatever the header claims.
  soup.positions.reserve(std::min<std::size_t>(3 * num_vertices, text.size()));
  for (long long v = 0; v < num_vertices; ++v) {
    if (!scanner.NextContentLine('#')) {
      throw MeshParseError(path, scanner.line_number(),
                           "the file ends after " + std::to_string(v) + " of " +
                               std::to_string(num_vertices) + " vertices");
    }
    ReadPosition(path, scanner, soup);
  }
  for (long long f = 0; f < num_faces; ++f) {
    if (!scanner.NextContentLine('#')) {
      throw MeshParseError(path, scanner.line_number(),
                           "the file ends after " + std::to_string(f) + " of " +
                               std::to_string(num_faces) + " faces");
    }
    ReadOffFace(path, scanner, f, soup);
  }
  return soup;
}

void FormatObj(const Mesh& mesh, std::string& out) {
  out += "# " + std::to_string(mesh.num_vertices()) + " vertices, " +
         std::to_string(mesh.num_faces()) + " faces\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    out += "v ";
    AppendNumbers(&mesh.positions[3 * v], 3, out);
    out += '\n';
  }
  for (const auto& face : mesh.faces) {
    out += "f ";
    AppendIndices(face, 1, out);  // OBJ counts from 1
    out += '\n';
  }
}

void FormatOff(const Mesh& mesh, std::string& out) {
  out += "OFF\n";
  out += std::to_string(mesh.num_vertices()) + " " +
         std::to_string(mesh.num_faces()) + " 0\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    AppendNumbers(&mesh.positions[3 * v], 3, out);
    out += '\n';
  }
  for (const auto& face : mesh.faces) {
    out += "3 ";
    AppendIndices(face, 0, out);
    out += '\n';
  }
}

}  // namespace cdsp::internal
