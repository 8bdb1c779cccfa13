// Curvature of bunny00 (37,706 vertices): regions, tensors and the tensor
// derivative. Targets (issue tracker): curvature at the smallest scale
// ≤ 50 ms, at 4 × the one-ring radius ≤ 1 s, derivative for all vertices at
// the smallest scale ≤ 0.5 s.
//
//   build/benchmarks/curvature_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>

#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/mesh_io.h"

namespace cdsp {
namespace {

struct Bunny {
  Mesh mesh = ReadMesh(std::string(CDSP_CGAL_MESH_DIR) + "/bunny00.off");
  MeshTopology topology = BuildTopology(mesh);
  double one_ring = AverageOneRingRadius(mesh, topology);
};

const Bunny& TheBunny() {
  static const Bunny bunny;
  return bunny;
}

void BM_Topology(benchmark::State& state) {
  const Bunny& b = TheBunny();
  for (auto _ : state) benchmark::DoNotOptimize(BuildTopology(b.mesh));
}

void BM_Regions(benchmark::State& state) {
  const Bunny& b = TheBunny();
  const double radius = state.range(0) * b.one_ring;
  for (auto _ : state)
    benchmark::DoNotOptimize(BuildRegions(b.mesh, b.topology, radius));
}

// The curvature field of the mesh: what cdsp_curvature and the score do.
void BM_CurvatureField(benchmark::State& state) {
  const Bunny& b = TheBunny();
  const RegionSet regions =
      BuildRegions(b.mesh, b.topology, state.range(0) * b.one_ring);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ComputeCurvatureField(b.mesh, b.topology, regions));
}

// Everything from a mesh with its topology to its curvatures at a scale:
// regions, then the field. This is what the targets above measure.
void BM_CurvatureFromScratch(benchmark::State& state) {
  const Bunny& b = TheBunny();
  const double radius = state.range(0) * b.one_ring;
  for (auto _ : state) {
    const RegionSet regions = BuildRegions(b.mesh, b.topology, radius);
    benchmark::DoNotOptimize(
        ComputeCurvatureField(b.mesh, b.topology, regions));
  }
}

// K and ∂K for every vertex: what one Jacobian evaluation of the
// curvature term needs.
void BM_TensorDerivative(benchmark::State& state) {
  const Bunny& b = TheBunny();
  const RegionSet regions =
      BuildRegions(b.mesh, b.topology, state.range(0) * b.one_ring);
  std::vector<const double*> positions;
  std::vector<Eigen::Matrix3d> derivative;
  for (auto _ : state) {
    for (int v = 0; v < b.mesh.num_vertices(); ++v) {
      positions.clear();
      for (int k = 0; k < regions.num_dependencies(v); ++k)
        positions.push_back(
            &b.mesh.positions[3 * regions.dependencies_of(v)[k]]);
      CurvatureTensor tensor;
      EvaluateCurvatureTensor(b.topology, regions, v, positions.data(), &tensor,
                              &derivative);
      benchmark::DoNotOptimize(derivative.data());
    }
  }
}

BENCHMARK(BM_Topology)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Regions)
    ->Arg(0)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CurvatureField)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CurvatureFromScratch)
    ->Arg(0)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TensorDerivative)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdsp

BENCHMARK_MAIN();
