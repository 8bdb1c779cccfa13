#include "cdsp/io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "cdsp/io/file_access.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_formats.h"

namespace cdsp {
namespace {

std::string Lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return text;
}

// Turns the file's polygons into triangles, recording the faces that are
// not triangles (unless they are to be split) as problems.
Mesh TriangulateSoup(const std::string& path, internal::PolygonSoup& soup,
                     bool triangulate) {
  Mesh mesh;
  mesh.positions = std::move(soup.positions);
  mesh.faces.reserve(soup.face_indices.size() / 3);
  int not_triangle = 0, too_few = 0;
  std::string first_not_triangle, first_too_few;
  for (int f = 0; f < soup.num_faces(); ++f) {
    const int begin = soup.face_offsets[f];
    const int size = soup.face_offsets[f + 1] - begin;
    auto describe = [&] {
      std::string text = "face " + std::to_string(f);
      if (!soup.face_lines.empty())
        text += " (line " + std::to_string(soup.face_lines[f]) + ")";
      return text + " has " + std::to_string(size) + " vertices";
    };
    if (size < 3) {
      if (too_few++ == 0) first_too_few = describe();
      continue;
    }
    if (size > 3 && !triangulate) {
      if (not_triangle++ == 0) first_not_triangle = describe();
      continue;
    }
    // A fan around the first corner; a triangle is a fan of one.
    const int* index = soup.face_indices.data() + begin;
    for (int k = 1; k + 1 < size; ++k)
      mesh.faces.push_back({index[0], index[k], index[k + 1]});
  }
  std::vector<MeshProblem> problems;
  if (not_triangle > 0) {
    problems.push_back(MakeMeshProblem(MeshProblemKind::kNotATriangle,
                                       not_triangle, first_not_triangle));
  }
  if (too_few > 0) {
    problems.push_back(MakeMeshProblem(MeshProblemKind::kTooFewVertices,
                                       too_few, first_too_few));
  }
  if (!problems.empty()) throw InvalidMeshError(path, std::move(problems));
  return mesh;
}

void CheckWritable(const std::string& path, const Mesh& mesh, MeshFormat format,
                   const WriteOptions& options,
                   const VertexAttributes* attributes) {
  auto fail = [&](const std::string& message) {
    throw InvalidInputError(path + ": " + message);
  };
  if (mesh.positions.size() % 3 != 0) fail("positions are not x, y, z triples");
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int index : mesh.faces[f]) {
      if (index < 0 || index >= mesh.num_vertices()) {
        fail("face " + std::to_string(f) + " refers to vertex " +
             std::to_string(index) + " of " +
             std::to_string(mesh.num_vertices()));
      }
    }
  }
  if (options.binary && format != MeshFormat::kPly &&
      format != MeshFormat::kStl)
    fail("binary output exists for .ply and .stl only");
  if (attributes == nullptr) return;
  if (format != MeshFormat::kPly &&
      (!attributes->colors.empty() || !attributes->scalars.empty()))
    fail("vertex colors and scalar properties can be written to .ply only");
  const auto n = static_cast<std::size_t>(mesh.num_vertices());
  if (!attributes->colors.empty() && attributes->colors.size() != n)
    fail("there are " + std::to_string(attributes->colors.size()) +
         " colors for " + std::to_string(n) + " vertices");
  for (const auto& scalar : attributes->scalars) {
    const bool reserved = scalar.name == "x" || scalar.name == "y" ||
                          scalar.name == "z" ||
                          (!attributes->colors.empty() &&
                           (scalar.name == "red" || scalar.name == "green" ||
                            scalar.name == "blue"));
    if (scalar.name.empty() || reserved ||
        scalar.name.find_first_of(" \t\r\n") != std::string::npos)
      fail("'" + scalar.name + "' cannot name a vertex property");
    if (scalar.values.size() != n)
      fail("property '" + scalar.name + "' has " +
           std::to_string(scalar.values.size()) + " values for " +
           std::to_string(n) + " vertices");
  }
}

}  // namespace

InvalidMeshError::InvalidMeshError(const std::string& path,
                                   std::vector<MeshProblem> problems)
    : InvalidInputError([&] {
        std::string text = path + ": invalid mesh: ";
        for (std::size_t i = 0; i < problems.size(); ++i)
          text += (i > 0 ? "; " : "") + problems[i].message;
        return text;
      }()),
      path_(path),
      problems_(std::move(problems)) {}

MeshFormat MeshFormatFromPath(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  const std::size_t dot = path.rfind('.');
  const std::string extension =
      dot == std::string::npos || (slash != std::string::npos && dot < slash)
          ? ""
          : Lowercase(path.substr(dot));
  if (extension == ".obj") return MeshFormat::kObj;
  if (extension == ".off") return MeshFormat::kOff;
  if (extension == ".ply") return MeshFormat::kPly;
  if (extension == ".stl") return MeshFormat::kStl;
  throw IoError(path,
                (extension.empty() ? std::string("no file extension")
                                   : "unknown extension '" + extension + "'") +
                    " (cdsp reads and writes .obj, .off, .ply, .stl)");
}

Mesh ParseMesh(const std::string& path, std::string_view content,
               const ReadOptions& options, VertexAttributes* attributes) {
  internal::PolygonSoup soup;
  switch (MeshFormatFromPath(path)) {
    case MeshFormat::kObj:
      soup = internal::ParseObj(path, content);
      break;
    case MeshFormat::kOff:
      soup = internal::ParseOff(path, content);
      break;
    case MeshFormat::kPly:
      soup = internal::ParsePly(path, content);
      break;
    case MeshFormat::kStl:
      soup = internal::ParseStl(path, content);
      break;
  }
  if (attributes != nullptr) *attributes = std::move(soup.attributes);
  Mesh mesh = TriangulateSoup(path, soup, options.triangulate);
  if (options.validate) {
    MeshValidation validation = ValidateMesh(mesh);
    if (!validation.ok()) throw InvalidMeshError(path, validation.errors());
  }
  return mesh;
}

Mesh ReadMesh(const std::string& path, const ReadOptions& options,
              VertexAttributes* attributes) {
  MeshFormatFromPath(
      path);  // an unknown extension fails before the file is read
  return ParseMesh(path, ReadFileContent(path), options, attributes);
}

std::string MeshFileContent(const std::string& path, const Mesh& mesh,
                            const WriteOptions& options,
                            const VertexAttributes* attributes) {
  const MeshFormat format = MeshFormatFromPath(path);
  CheckWritable(path, mesh, format, options, attributes);
  std::string content;
  switch (format) {
    case MeshFormat::kObj:
      internal::FormatObj(mesh, content);
      break;
    case MeshFormat::kOff:
      internal::FormatOff(mesh, content);
      break;
    case MeshFormat::kPly:
      internal::FormatPly(mesh, attributes, options.binary, content);
      break;
    case MeshFormat::kStl:
      internal::FormatStl(mesh, options.binary, content);
      break;
  }
  return content;
}

void WriteMesh(const std::string& path, const Mesh& mesh,
               const WriteOptions& options,
               const VertexAttributes* attributes) {
  WriteFileAtomically(path, MeshFileContent(path, mesh, options, attributes));
}

namespace internal {

void AppendNumbers(const double* values, int count, std::string& out) {
  for (int k = 0; k < count; ++k) {
    if (k > 0) out += ' ';
    AppendNumber(values[k], out);
  }
}

void AppendIndices(const std::array<int, 3>& face, int offset,
                   std::string& out) {
  for (int k = 0; k < 3; ++k) {
    if (k > 0) out += ' ';
    AppendNumber(static_cast<long long>(face[k]) + offset, out);
  }
}

}  // namespace internal
}  // namespace cdsp
