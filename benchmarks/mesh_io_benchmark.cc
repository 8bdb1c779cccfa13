// Reading, validating and writing real meshes, next to OpenMesh's reader.
//
//   build/benchmarks/mesh_io_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <string>

#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_validation.h"
#include "cdsp/openmesh/openmesh_conversion.h"

namespace cdsp {
namespace {

const std::string kBunny00 = std::string(CDSP_CGAL_MESH_DIR) + "/bunny00.off";

// The large mesh: libcgal-demo's refined_elephant after one √3 subdivision
// (133,388 vertices), written once as binary PLY into a temporary file
// removed at exit.
class LargePly {
 public:
  LargePly()
      : path_("/tmp/cdsp-benchmark-large-" + std::to_string(::getpid()) +
              ".ply") {
    WriteOptions binary;
    binary.binary = true;
    WriteMesh(path_,
              Sqrt3Subdivide(ReadMesh(std::string(CDSP_CGAL_MESH_DIR) +
                                      "/refined_elephant.off"),
                             1),
              binary);
  }
  ~LargePly() { ::unlink(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};
const LargePly kLarge;

void BM_ReadMeshCdsp(benchmark::State& state, const std::string& path) {
  for (auto _ : state) benchmark::DoNotOptimize(ReadMesh(path));
}

void BM_ReadMeshOpenMesh(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    OpenMeshTriangleMesh mesh;
    if (!OpenMesh::IO::read_mesh(mesh, path))
      state.SkipWithError("read failed");
    benchmark::DoNotOptimize(mesh.n_vertices());
  }
}

void BM_ValidateMesh(benchmark::State& state, const std::string& path) {
  const Mesh mesh = ReadMesh(path);
  for (auto _ : state) benchmark::DoNotOptimize(ValidateMesh(mesh));
}

void BM_WriteMesh(benchmark::State& state, const std::string& path,
                  const char* extension, bool binary) {
  const Mesh mesh = ReadMesh(path);
  const std::string target =
      "/tmp/cdsp-benchmark-" + std::to_string(::getpid()) + extension;
  WriteOptions options;
  options.binary = binary;
  for (auto _ : state) WriteMesh(target, mesh, options);
  ::unlink(target.c_str());
}

BENCHMARK_CAPTURE(BM_ReadMeshCdsp, bunny00_off, kBunny00)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadMeshOpenMesh, bunny00_off, kBunny00)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadMeshCdsp, large_ply, kLarge.path())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadMeshOpenMesh, large_ply, kLarge.path())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ValidateMesh, large_ply, kLarge.path())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteMesh, large_ascii_ply, kLarge.path(), ".ply", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteMesh, large_binary_ply, kLarge.path(), ".ply", true)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdsp

BENCHMARK_MAIN();
