#ifndef CDSP_IO_MESH_IO_H_
#define CDSP_IO_MESH_IO_H_

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// The mesh file formats cdsp reads and writes, chosen by file extension
/// (case-insensitive): .obj, .off, .ply (ASCII or binary, either byte
/// order), .stl (ASCII or binary).
enum class MeshFormat { kObj, kOff, kPly, kStl };

/// The format of `path` from its extension. Throws IoError for any other
/// extension.
MeshFormat MeshFormatFromPath(const std::string& path);

/// A named per-vertex value, written as a PLY vertex property.
struct ScalarProperty {
  std::string name;
  std::vector<double> values;  ///< one per vertex
};

/// Optional per-vertex data that PLY files carry beside positions.
struct VertexAttributes {
  std::vector<std::array<std::uint8_t, 3>>
      colors;  ///< empty, or RGB per vertex
  std::vector<ScalarProperty> scalars;
};

struct ReadOptions {
  /// Split polygons with more than three vertices into triangle fans
  /// instead of refusing the file.
  bool triangulate = false;
  /// Run ValidateMesh and throw InvalidMeshError when it finds an error.
  bool validate = true;
};

/// Reads a triangle mesh. Vertices keep the file's order and count,
/// unreferenced ones included; coordinates are read as doubles, correctly
/// rounded. STL stores no shared vertices: corners with bit-identical
/// coordinates become one vertex, in order of first appearance.
///
/// When `attributes` is given, it receives a PLY file's per-vertex colors
/// (red, green, blue) and every other numeric vertex property as a scalar;
/// it is left empty for the other formats.
///
/// Throws IoError (missing, unreadable file, unknown extension),
/// MeshParseError (content that does not follow the format, with its line)
/// and InvalidMeshError (faces that are not triangles, or, with
/// `options.validate`, any error of ValidateMesh). The file is only ever
/// opened for reading.
Mesh ReadMesh(const std::string& path, const ReadOptions& options = {},
              VertexAttributes* attributes = nullptr);

/// Parses `content`, the bytes of a mesh file named `path`, as ReadMesh
/// does: the format comes from `path`'s extension, which also names the
/// input in error messages. Throws as ReadMesh does, without touching any
/// file.
Mesh ParseMesh(const std::string& path, std::string_view content,
               const ReadOptions& options = {},
               VertexAttributes* attributes = nullptr);

struct WriteOptions {
  /// Binary encoding: little-endian PLY (bit-exact doubles) or binary STL
  /// (32-bit floats, as the format prescribes). Text otherwise; text output
  /// prints the shortest decimal that reads back as the same double.
  bool binary = false;
};

/// Writes `mesh` in the format of `path`'s extension, keeping the vertex
/// count and order (STL, which has no shared vertices, writes three corners
/// per face). `attributes` (colors and scalars) can be written to PLY only.
///
/// The write is atomic: the data goes to a temporary file in the target's
/// folder, which is renamed over `path` only once complete. On any failure
/// no file is left behind and an existing `path` is untouched.
///
/// Throws IoError (unknown extension, folder missing or not writable, disk
/// full) and InvalidInputError (indices out of range, attributes of the
/// wrong size or for a format that cannot hold them, binary OBJ or OFF).
void WriteMesh(const std::string& path, const Mesh& mesh,
               const WriteOptions& options = {},
               const VertexAttributes* attributes = nullptr);

/// The bytes WriteMesh would write to `path`, without writing them: for
/// programs that prepare several outputs and write them together
/// (WriteFilesAtomically). Throws as WriteMesh does before writing.
std::string MeshFileContent(const std::string& path, const Mesh& mesh,
                            const WriteOptions& options = {},
                            const VertexAttributes* attributes = nullptr);

}  // namespace cdsp

#endif  // CDSP_IO_MESH_IO_H_
