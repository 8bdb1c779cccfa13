#ifndef CDSP_IO_MESH_FORMATS_H_
#define CDSP_IO_MESH_FORMATS_H_

#include <string>
#include <string_view>
#include <vector>

#include "cdsp/core/format.h"
#include "cdsp/core/mesh.h"
#include "cdsp/io/mesh_io.h"

namespace cdsp::internal {

/// A mesh as a file stores it, before any check: polygons of any size and
/// indices that may be out of range.
struct PolygonSoup {
  std::vector<double> positions;
  std::vector<int> face_offsets = {
      0};  ///< polygon f is face_indices[offsets[f] .. offsets[f+1])
  std::vector<int> face_indices;
  std::vector<int>
      face_lines;  ///< line of each face in a text file; empty for binary files
  VertexAttributes attributes;

  int num_faces() const { return static_cast<int>(face_offsets.size()) - 1; }
  void EndFace(int line) {
    face_offsets.push_back(static_cast<int>(face_indices.size()));
    if (line > 0) face_lines.push_back(line);
  }
};

// Readers: `path` is used in error messages only. They throw MeshParseError.
PolygonSoup ParseObj(const std::string& path, std::string_view text);
PolygonSoup ParseOff(const std::string& path, std::string_view text);
PolygonSoup ParsePly(const std::string& path, std::string_view data);
PolygonSoup ParseStl(const std::string& path, std::string_view data);

// Writers append the file's bytes to `out`. Vertex count and order are kept.
void FormatObj(const Mesh& mesh, std::string& out);
void FormatOff(const Mesh& mesh, std::string& out);
void FormatPly(const Mesh& mesh, const VertexAttributes* attributes,
               bool binary, std::string& out);
void FormatStl(const Mesh& mesh, bool binary, std::string& out);

/// Appends `count` values separated by single spaces.
void AppendNumbers(const double* values, int count, std::string& out);
/// Appends a face's three indices plus `offset`, separated by spaces.
void AppendIndices(const std::array<int, 3>& face, int offset,
                   std::string& out);

}  // namespace cdsp::internal

#endif  // CDSP_IO_MESH_FORMATS_H_
