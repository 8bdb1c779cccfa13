// The embedding API: cdsp's energy added to a problem of the caller's own.
#include "solver/shape_energy.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>

#include "curvature/procedural_shapes.h"
#include "solver/reconstruction.h"

namespace cdsp {
namespace {

// Pulls one vertex to a point: the caller's own residual.
struct Pull {
  template <typename T>
  bool operator()(const T* p, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = 10.0 * (p[i] - goal[i]);
    return true;
  }
  double goal[3];
};

TEST(ShapeEnergy, BlocksCoverTheTermsAndNameTheirVertices) {
  const Mesh sphere = Icosphere(2, 1).mesh;
  const ShapeEnergy energy(sphere, {MeshCurvatureTargets(sphere)});
  std::vector<double> x = sphere.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  const int n = sphere.num_vertices(), f = sphere.num_faces();
  EXPECT_EQ(blocks.curvature.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(blocks.metric.size(), static_cast<std::size_t>(f));  // conformal: one per face
  EXPECT_EQ(blocks.guard.size(), static_cast<std::size_t>(f));
  EXPECT_EQ(blocks.displacement.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(blocks.vertex_offsets.size(), static_cast<std::size_t>(2 * n + 2 * f + 1));
  EXPECT_EQ(problem.NumResidualBlocks(), 2 * n + 2 * f);
  // Each block's vertex list is exactly its parameter blocks.
  const std::vector<ceres::ResidualBlockId>* terms[] = {&blocks.curvature, &blocks.metric, &blocks.guard,
                                                         &blocks.displacement};
  int block = 0;
  for (const auto* term : terms) {
    for (ceres::ResidualBlockId id : *term) {
      std::vector<double*> parameters;
      problem.GetParameterBlocksForResidualBlock(id, &parameters);
      ASSERT_EQ(parameters.size(),
                static_cast<std::size_t>(blocks.vertex_offsets[block + 1] - blocks.vertex_offsets[block]));
      for (std::size_t k = 0; k < parameters.size(); ++k)
        EXPECT_EQ(parameters[k], &x[3 * blocks.vertices[blocks.vertex_offsets[block] + k]]);
      ++block;
    }
  }
  // At the mesh itself with its own curvatures every term is zero, and σ
  // has nothing to achieve.
  EXPECT_NEAR(BlocksCost(problem, blocks.curvature), 0, 1e-20);
  EXPECT_NEAR(BlocksCost(problem, blocks.metric), 0, 1e-20);
  EXPECT_EQ(BlocksCost(problem, blocks.displacement), 0);
  EXPECT_EQ(energy.Evaluate(x.data()).overall.sigma(), 1);
}

TEST(ShapeEnergy, MixedWithTheCallersResidualAndSolverSettings) {
  // κ → κ/2 on a unit sphere while one vertex is pulled to a point of the
  // radius-2 sphere the targets describe: both are met.
  const Mesh sphere = Icosphere(2, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  ScaleCurvature(targets, 0.5);
  const ShapeEnergy energy(sphere, {targets});
  std::vector<double> x = sphere.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  EXPECT_EQ(energy.Evaluate(x.data()).overall.sigma(), 0);
  const double curvature_cost_before = BlocksCost(problem, blocks.curvature);
  const Eigen::Vector3d goal = 2 * sphere.vertex(0);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Pull, 3, 3>(new Pull{{goal.x(), goal.y(), goal.z()}}),
                           nullptr, &x[0]);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 40;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(&x[0]) - goal).norm(), 0.05);
  EXPECT_GT(energy.Evaluate(x.data()).overall.sigma(), 0.95);
  EXPECT_LT(BlocksCost(problem, blocks.curvature), 0.01 * curvature_cost_before);
}

TEST(ShapeEnergy, TheSameTermsAsTheReconstruction) {
  // One solve of Reconstruct equals ShapeEnergy in a problem with the same
  // solver settings: the embedding adds exactly the solver's energy.
  const Mesh torus = Torus(3, 1, 16, 8).mesh;
  TargetField targets = MeshCurvatureTargets(torus);
  ClampCurvature(targets, -0.2, 0.8);
  ReconstructionOptions reconstruction;
  reconstruction.threads = 1;
  reconstruction.max_outer_iterations = 1;
  reconstruction.max_lm_iterations = 1;
  reconstruction.ordering = FillOrdering::kSolverDefault;
  double reconstruction_cost = 0;
  reconstruction.inspect_solve = [&](const SolveInspection& inspection) {
    inspection.problem->Evaluate(ceres::Problem::EvaluateOptions(), &reconstruction_cost, nullptr, nullptr,
                                 nullptr);
  };
  Reconstruct(torus, {targets}, std::vector<bool>(torus.num_vertices(), false), reconstruction);
  const ShapeEnergy energy(torus, {targets}, reconstruction);
  std::vector<double> x = torus.positions;
  ceres::Problem problem;
  energy.AddTo(problem, x.data());
  double start_cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &start_cost, nullptr, nullptr, nullptr);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 1;
  options.initial_trust_region_radius = reconstruction.initial_trust_radius;
  options.num_threads = 1;
  options.function_tolerance = options.parameter_tolerance = reconstruction.epsilon;
  options.gradient_tolerance = reconstruction.epsilon * reconstruction.epsilon * (1 + start_cost);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_GT(start_cost, 0);
  EXPECT_NEAR(summary.final_cost, reconstruction_cost, 1e-12 * start_cost);
}

TEST(ShapeEnergy, RefusesWhatDoesNotFit) {
  const Mesh sphere = Icosphere(1, 1).mesh;
  const Mesh other = Icosphere(2, 1).mesh;
  EXPECT_THROW(ShapeEnergy(sphere, {}), InvalidInputError);
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(other)}), InvalidInputError);
  ShapeEnergyOptions negative;
  negative.metric_weight = -1;
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(sphere)}, negative), InvalidInputError);
  TargetField nan = MeshCurvatureTargets(sphere);
  nan.k1[3] = std::nan("");
  EXPECT_THROW(ShapeEnergy(sphere, {nan}), InvalidInputError);
  const ShapeEnergy energy(sphere, {MeshCurvatureTargets(sphere)});
  std::vector<double> x = other.positions;
  ceres::Problem problem;
  EXPECT_THROW(energy.AddTo(problem, x.data(), other), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
