// Analytic against numeric (central differences) Jacobians, term by term.
// The curvature term on bunny00 vertices grouped by valence (4–9) at
// scales 0, 2 and 4 × the one-ring radius; time per residual block with
// its Jacobian.
//
//   build/benchmarks/residuals_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/residuals/conformal_cost_function.h"
#include "cdsp/residuals/curvature_cost_function.h"
#include "cdsp/residuals/displacement_cost_function.h"
#include "cdsp/residuals/isometric_cost_function.h"

namespace cdsp {
namespace {

struct Bunny {
  Mesh mesh = ReadMesh(std::string(CDSP_CGAL_MESH_DIR) + "/bunny00.off");
  std::shared_ptr<const MeshTopology> topology =
      std::make_shared<const MeshTopology>(BuildTopology(mesh));
  double one_ring = AverageOneRingRadius(mesh, *topology);
  std::map<int, std::shared_ptr<const RegionSet>> regions;  // by scale

  const std::shared_ptr<const RegionSet>& RegionsAt(int scale) {
    auto& r = regions[scale];
    if (!r)
      r = std::make_shared<const RegionSet>(
          BuildRegions(mesh, *topology, scale * one_ring));
    return r;
  }
  // Up to 64 vertices of the given valence.
  std::vector<int> WithValence(int valence) const {
    std::vector<int> found;
    for (int v = 0; v < mesh.num_vertices() && found.size() < 64; ++v)
      if (topology->vertex_edge_offsets[v + 1] -
              topology->vertex_edge_offsets[v] ==
          valence)
        found.push_back(v);
    return found;
  }
};

Bunny& TheBunny() {
  static Bunny bunny;
  return bunny;
}

void RunCurvature(benchmark::State& state, bool analytic) {
  Bunny& b = TheBunny();
  const int valence = static_cast<int>(state.range(0));
  const auto& regions = b.RegionsAt(static_cast<int>(state.range(1)));
  const std::vector<int> vertices = b.WithValence(valence);
  if (vertices.empty()) {
    state.SkipWithError("no vertex of this valence");
    return;
  }
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  std::vector<std::vector<double*>> blocks;
  std::vector<std::vector<std::vector<double>>> storage;
  std::vector<std::vector<double*>> jacobians;
  for (int v : vertices) {
    if (analytic) {
      costs.push_back(std::make_unique<CurvatureCostFunction>(
          b.topology, regions, v, 1, 0, kTargetK1 | kTargetK2, 1));
    } else {
      costs.push_back(NumericCurvatureCostFunction(b.topology, regions, v, 1, 0,
                                                   kTargetK1 | kTargetK2, 1));
    }
    blocks.push_back(
        CurvatureParameterBlocks(*regions, v, b.mesh.positions.data()));
    storage.emplace_back(blocks.back().size(), std::vector<double>(6));
    jacobians.emplace_back();
    for (auto& j : storage.back()) jacobians.back().push_back(j.data());
  }
  double residuals[2];
  for (auto _ : state) {
    for (std::size_t i = 0; i < costs.size(); ++i) {
      costs[i]->Evaluate(blocks[i].data(), residuals, jacobians[i].data());
      benchmark::DoNotOptimize(residuals);
    }
  }
  state.SetItemsProcessed(state.iterations() * costs.size());
  // Seconds per vertex (residual block with Jacobian).
  state.counters["per_vertex"] =
      benchmark::Counter(static_cast<double>(costs.size()),
                         benchmark::Counter::kIsIterationInvariantRate |
                             benchmark::Counter::kInvert);
}

void BM_CurvatureAnalytic(benchmark::State& state) {
  RunCurvature(state, true);
}
void BM_CurvatureNumeric(benchmark::State& state) {
  RunCurvature(state, false);
}

void CurvatureArguments(benchmark::internal::Benchmark* b) {
  for (int scale : {0, 2, 4})
    for (int valence = 4; valence <= 9; ++valence) b->Args({valence, scale});
}
BENCHMARK(BM_CurvatureAnalytic)->Apply(CurvatureArguments);
BENCHMARK(BM_CurvatureNumeric)->Apply(CurvatureArguments);

// The fixed-size terms on one triangle.
template <typename Make>
void RunFixed(benchmark::State& state, Make make) {
  double a[3] = {0.1, 0.2, 0}, b[3] = {1, 0.1, 0.2}, c[3] = {0.2, 1.1, -0.1};
  const double* parameters[] = {a, b, c};
  double j0[9], j1[9], j2[9];
  double* jacobians[] = {j0, j1, j2};
  double residuals[3];
  const std::unique_ptr<ceres::CostFunction> cost = make();
  for (auto _ : state) {
    cost->Evaluate(parameters, residuals, jacobians);
    benchmark::DoNotOptimize(residuals);
    benchmark::DoNotOptimize(j0);
  }
}

void BM_ConformalAnalytic(benchmark::State& state) {
  RunFixed(state, [] {
    return std::make_unique<ConformalCostFunction>(
        std::array<double, 3>{1, 1, 1}, 1);
  });
}
void BM_ConformalNumeric(benchmark::State& state) {
  RunFixed(state, [] { return NumericConformalCostFunction({1, 1, 1}, 1); });
}
void BM_IsometricAnalytic(benchmark::State& state) {
  RunFixed(state,
           [] { return std::make_unique<IsometricCostFunction>(1.0, 1.0); });
}
void BM_IsometricNumeric(benchmark::State& state) {
  RunFixed(state, [] { return NumericIsometricCostFunction(1.0, 1.0); });
}
void BM_DisplacementAnalytic(benchmark::State& state) {
  RunFixed(state, [] {
    return std::make_unique<DisplacementCostFunction>(
        std::array<double, 3>{0, 0, 0}, 1);
  });
}
void BM_DisplacementNumeric(benchmark::State& state) {
  RunFixed(state, [] { return NumericDisplacementCostFunction({0, 0, 0}, 1); });
}
BENCHMARK(BM_ConformalAnalytic);
BENCHMARK(BM_ConformalNumeric);
BENCHMARK(BM_IsometricAnalytic);
BENCHMARK(BM_IsometricNumeric);
BENCHMARK(BM_DisplacementAnalytic);
BENCHMARK(BM_DisplacementNumeric);

}  // namespace
}  // namespace cdsp

BENCHMARK_MAIN();
