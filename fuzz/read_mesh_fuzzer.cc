// Fuzz target: reading and validating one mesh format (CDSP_FUZZ_EXTENSION).
//
// Any input may be refused with cdsp's documented errors; anything else
// (a crash, a sanitizer report, another exception) is a bug. A mesh that is
// read must also write, and read back with the same faces (and, except for
// STL's float triangle soup, the same vertices bit for bit).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cdsp/core/errors.h"
#include "cdsp/io/mesh_io.h"

namespace {

const std::string kName = std::string("input") + CDSP_FUZZ_EXTENSION;

void ReadBack(const cdsp::Mesh& mesh, bool binary) {
  cdsp::WriteOptions options;
  options.binary = binary;
  const std::string bytes = cdsp::MeshFileContent(kName, mesh, options);
  cdsp::ReadOptions unchecked;
  unchecked.validate = false;  // STL's float rounding may merge vertices
  const cdsp::Mesh again = cdsp::ParseMesh(kName, bytes, unchecked);
  // STL keeps no shared vertices and stores floats, so only its faces count.
  if (again.num_faces() != mesh.num_faces()) std::abort();
  if (std::string_view(CDSP_FUZZ_EXTENSION) != ".stl" &&
      (again.positions != mesh.positions || again.faces != mesh.faces))
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string_view content(reinterpret_cast<const char*>(data), size);
  for (const bool triangulate : {false, true}) {
    cdsp::ReadOptions options;
    options.triangulate = triangulate;
    cdsp::Mesh mesh;
    try {
      mesh = cdsp::ParseMesh(kName, content, options);
    } catch (const cdsp::Error&) {
      continue;  // refused with a message: what bad input should get
    }
    // Writing what was read must not fail (an exception here is a finding).
    ReadBack(mesh, false);
    if (std::string_view(CDSP_FUZZ_EXTENSION) == ".ply" ||
        std::string_view(CDSP_FUZZ_EXTENSION) == ".stl")
      ReadBack(mesh, true);
  }
  return 0;
}
