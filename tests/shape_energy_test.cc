// The embedding API: cdsp's energy added to a problem of the caller's own.
#include "cdsp/solver/shape_energy.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/solver/reconstruction.h"
#include "tests/test_support.h"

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

TEST(ShapeEnergy, BlocksCoverTheTermsOverTheirVertices) {
  const Mesh sphere = Icosphere(2, 1).mesh;
  const ShapeEnergy energy(sphere, {MeshCurvatureTargets(sphere)});
  std::vector<double> x = sphere.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  const int n = sphere.num_vertices(), f = sphere.num_faces();
  EXPECT_EQ(blocks.Of("curvature").size(), static_cast<std::size_t>(n));
  EXPECT_EQ(blocks.Of("metric").size(),
            static_cast<std::size_t>(f));  // conformal: one per face
  EXPECT_EQ(blocks.Of("angle_barrier").size(), static_cast<std::size_t>(f));
  EXPECT_EQ(blocks.Of("fold_guard").size(), static_cast<std::size_t>(f));
  EXPECT_EQ(blocks.Of("displacement").size(), static_cast<std::size_t>(n));
  // The crease barrier: every edge of the closed sphere (3f / 2).
  EXPECT_EQ(blocks.Of("hinge_barrier").size(), static_cast<std::size_t>(3 * f / 2));
  EXPECT_EQ(problem.NumResidualBlocks(), 2 * n + 3 * f + 3 * f / 2);
  // Face terms depend on their face's three corners, in order.
  for (const auto* term : {&blocks.Of("metric"), &blocks.Of("angle_barrier"),
                           &blocks.Of("fold_guard")}) {
    for (int i = 0; i < f; ++i) {
      std::vector<double*> parameters;
      problem.GetParameterBlocksForResidualBlock((*term)[i], &parameters);
      ASSERT_EQ(parameters.size(),
                term == &blocks.Of("fold_guard")
                    ? 6u
                    : 3u);  // the guard: and the neighbours' apexes
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(parameters[k], &x[3 * sphere.faces[i][k]]);
    }
  }
  // An icosphere's angles are all above the 15° floor: the barrier is zero.
  EXPECT_EQ(BlocksCost(problem, blocks.Of("angle_barrier")), 0);
  EXPECT_EQ(BlocksCost(problem, blocks.Of("hinge_barrier")), 0);
  // At the mesh itself with its own curvatures every term is zero, and σ
  // has nothing to achieve.
  EXPECT_NEAR(BlocksCost(problem, blocks.Of("curvature")), 0, 1e-20);
  EXPECT_NEAR(BlocksCost(problem, blocks.Of("metric")), 0, 1e-20);
  EXPECT_EQ(BlocksCost(problem, blocks.Of("displacement")), 0);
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
  const double curvature_cost_before =
      BlocksCost(problem, blocks.Of("curvature"));
  const Eigen::Vector3d goal = 2 * sphere.vertex(0);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Pull, 3, 3>(
                               new Pull{{goal.x(), goal.y(), goal.z()}}),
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
  EXPECT_LT(BlocksCost(problem, blocks.Of("curvature")),
            0.01 * curvature_cost_before);
}

TEST(ShapeEnergy, TheSameTermsAsTheReconstruction) {
  // One solve of Reconstruct equals ShapeEnergy in a problem with the same
  // solver settings: the embedding adds exactly the solver's energy.
  const Mesh torus = Torus(3, 1, 16, 8).mesh;
  TargetField targets = MeshCurvatureTargets(torus);
  ClampCurvature(targets, -0.2, 0.8);
  ReconstructionOptions reconstruction;
  reconstruction.single_solve = false;  // no reference resets, no constant
  reconstruction.threads = 1;
  reconstruction.max_outer_iterations = 1;
  reconstruction.max_lm_iterations = 1;
  reconstruction.ordering = FillOrdering::kSolverDefault;
  double reconstruction_cost = 0;
  reconstruction.inspect_solve = [&](const SolveInspection& inspection) {
    inspection.problem->Evaluate(ceres::Problem::EvaluateOptions(),
                                 &reconstruction_cost, nullptr, nullptr,
                                 nullptr);
  };
  Reconstruct(torus, {targets}, std::vector<bool>(torus.num_vertices(), false),
              reconstruction);
  const ShapeEnergy energy(torus, {targets}, reconstruction);
  std::vector<double> x = torus.positions;
  ceres::Problem problem;
  energy.AddTo(problem, x.data());
  double start_cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &start_cost, nullptr,
                   nullptr, nullptr);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 1;
  options.initial_trust_region_radius = reconstruction.initial_trust_radius;
  options.num_threads = 1;
  options.function_tolerance = options.parameter_tolerance =
      reconstruction.epsilon;
  options.gradient_tolerance =
      reconstruction.epsilon * reconstruction.epsilon * (1 + start_cost);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_GT(start_cost, 0);
  EXPECT_NEAR(summary.final_cost, reconstruction_cost, 1e-12 * start_cost);
}

TEST(ShapeEnergy, TheBarrierKeepsTheInputsOwnSlivers) {
  // A bump's grid with its centre vertex pushed towards the one below it:
  // corners under the 15° floor, whose floors are then their own angles, so
  // the input costs nothing and a thinner corner does.
  const Mesh grid = HeightField(GaussianBump(0.1, 0.5), 1, 4).mesh;
  const int centre = 12, below = 7;  // (0, 0) and (0, −0.5) on the 5 × 5 grid
  auto squeezed = [&](double amount) {  // the fraction of the way there
    Mesh mesh = grid;
    for (int k = 0; k < 3; ++k)
      mesh.positions[3 * centre + k] +=
          amount *
          (grid.positions[3 * below + k] - grid.positions[3 * centre + k]);
    return mesh;
  };
  auto smallest_angle = [](const Mesh& mesh) {
    double smallest = 180;
    for (const auto& face : mesh.faces)
      for (int j = 0; j < 3; ++j)
        smallest =
            std::min(smallest, CornerAngle(mesh.vertex(face[j]),
                                           mesh.vertex(face[(j + 1) % 3]),
                                           mesh.vertex(face[(j + 2) % 3])) *
                                   kDegreesPerRadian);
    return smallest;
  };
  const Mesh input = squeezed(0.9);
  const double smallest = smallest_angle(input);
  ASSERT_LT(smallest, 15);
  const ShapeEnergy energy(input, {MeshCurvatureTargets(input)});
  std::vector<double> x = input.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  EXPECT_EQ(BlocksCost(problem, blocks.Of("angle_barrier")), 0);
  EXPECT_EQ(BlocksCost(problem, blocks.Of("hinge_barrier")), 0);
  const Mesh thinner = squeezed(0.91);
  std::copy(thinner.positions.begin(), thinner.positions.end(),
            x.begin());  // the problem's buffer
  EXPECT_GT(BlocksCost(problem, blocks.Of("angle_barrier")), 0);
  EXPECT_TRUE(std::isfinite(BlocksCost(problem, blocks.Of("angle_barrier"))));
  // Below half the mesh's smallest angle a corner is refused: the cost is
  // infinite. The wall is the same for every corner.
  for (const auto& corners : energy.sliver_angles())
    for (double wall : corners)
      EXPECT_NEAR(wall * kDegreesPerRadian, std::min(5.0, smallest / 2), 1e-9);
  const Mesh sliver = squeezed(0.99);
  ASSERT_LT(smallest_angle(sliver), smallest / 2);
  std::copy(sliver.positions.begin(), sliver.positions.end(), x.begin());
  EXPECT_EQ(BlocksCost(problem, blocks.Of("angle_barrier")),
            std::numeric_limits<double>::infinity());
  // Without the floors of its own, the same input would pay for them.
  const ShapeEnergy fresh(grid, {MeshCurvatureTargets(grid)});
  ceres::Problem other;
  std::vector<double> y = input.positions;
  EXPECT_GT(BlocksCost(other, fresh.AddTo(other, y.data()).Of("angle_barrier")),
            0);
}

TEST(ShapeEnergy, TheGuardRefusesAFoldNotATurn) {
  // The whole sphere turned upside down (a half turn about x) folds no
  // face over its neighbours: the guard lets it pass.
  const Mesh sphere = Icosphere(2, 1).mesh;
  const ShapeEnergy energy(sphere, {MeshCurvatureTargets(sphere)});
  std::vector<double> x = sphere.positions;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    x[3 * v + 1] *= -1;
    x[3 * v + 2] *= -1;
  }
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  double cost = 0;
  EXPECT_TRUE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost,
                               nullptr, nullptr, nullptr));
  EXPECT_EQ(blocks.guard_refusals->load(), 0);
  // One vertex moved across one of its edges (a, b) to the far side: its
  // face folds onto the face beyond the edge. (Pushed straight in past its
  // neighbours' plane it would only make a crease.)
  const auto& face = sphere.faces[0];
  const int v = face[0], a = face[1], b = face[2];
  for (int k = 0; k < 3; ++k)
    x[3 * v + k] = x[3 * a + k] + x[3 * b + k] - x[3 * v + k];
  EXPECT_FALSE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost,
                                nullptr, nullptr, nullptr));
  EXPECT_GT(blocks.guard_refusals->load(), 0);
}

TEST(ShapeEnergy, TheMeshWideGuardRefusesWhatThePerFaceGuardsRefuse) {
  // Random shakes of growing size, some folding faces and some not: the
  // evaluation callback with its verdict row refuses exactly the points the
  // per-face guards refuse.
  const Mesh sphere = Icosphere(2, 1).mesh;
  const ShapeEnergy energy(sphere, {MeshCurvatureTargets(sphere)});
  std::vector<double> x = sphere.positions, y = sphere.positions;
  ceres::Problem per_face;
  const EnergyBlocks face_blocks = energy.AddTo(per_face, x.data());
  auto refusals = std::make_shared<std::atomic<int>>(0);
  const std::unique_ptr<MeshFoldGuard> guard =
      energy.MakeFoldGuard(y.data(), refusals);
  ceres::Problem::Options with_callback;
  with_callback.evaluation_callback = guard.get();
  ceres::Problem mesh_wide(with_callback);
  const EnergyBlocks mesh_blocks =
      energy.AddTo(mesh_wide, y.data(), sphere, false);
  EXPECT_TRUE(mesh_blocks.Of("fold_guard").empty());
  const ceres::ResidualBlockId verdict = mesh_wide.AddResidualBlock(
      new FoldVerdict(guard.get()), nullptr, y.data());
  std::mt19937 random(5);
  int refused = 0, passed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::normal_distribution<double> shake(0, 0.01 * (trial + 1));
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = y[i] = sphere.positions[i] + shake(random);
    // The guards alone: a shake this size also makes slivers the barrier
    // refuses.
    const bool face_ok =
        std::isfinite(BlocksCost(per_face, face_blocks.Of("fold_guard")));
    const bool mesh_ok = std::isfinite(BlocksCost(mesh_wide, {verdict}));
    EXPECT_EQ(face_ok, mesh_ok) << "trial " << trial;
    (face_ok ? passed : refused) += 1;
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(passed, 0);
  EXPECT_EQ(refusals->load(), refused);
  EXPECT_GT(face_blocks.guard_refusals->load(), 0);
}

TEST(ShapeEnergy, AnInputWithAFoldIsAValidStart) {
  // Scans come with folds (one face turned over its neighbours): the guard
  // measures against the input, so the input itself passes.
  // Face 0's corner v moved into the plane of the face across edge (a, b),
  // halfway to that face's apex d: the two faces lie folded flat, 180°.
  Mesh folded = Icosphere(2, 1).mesh;
  const auto& face = folded.faces[0];
  const int v = face[0], a = face[1], b = face[2];
  int d = -1;
  for (const auto& other : folded.faces)
    for (int j = 0; j < 3; ++j)
      if (other[j] == b && other[(j + 1) % 3] == a) d = other[(j + 2) % 3];
  ASSERT_GE(d, 0);
  for (int k = 0; k < 3; ++k) {
    const double middle =
        0.5 * (folded.positions[3 * a + k] + folded.positions[3 * b + k]);
    folded.positions[3 * v + k] =
        middle + 0.5 * (folded.positions[3 * d + k] - middle);
  }
  const ShapeEnergy energy(folded, {MeshCurvatureTargets(folded)});
  std::vector<double> x = folded.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  double cost = 0;
  EXPECT_TRUE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost,
                               nullptr, nullptr, nullptr));
  EXPECT_EQ(blocks.guard_refusals->load(), 0);
}

TEST(ShapeEnergy, TheFoldLimitNeverRefusesTheInputsOwnAngle) {
  const double pi = kPi, fold = 150 * pi / 180;
  EXPECT_DOUBLE_EQ(FoldLimit(0.1, fold), fold);
  EXPECT_DOUBLE_EQ(FoldLimit(150 * pi / 180, fold),
                   160 * pi / 180);  // 10° beyond a sharp crease
  for (double angle : {170.0, 179.5, 180.0})
    EXPECT_GE(FoldLimit(angle * pi / 180, fold), angle * pi / 180) << angle;
}

// The torus moved smoothly: stretched along x and twisted a little.
Mesh Deformed(const Mesh& mesh, double stretch, double twist) {
  Mesh moved = mesh;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertex(v);
    const double a = twist * p.z();
    moved.positions[3 * v] =
        stretch * (std::cos(a) * p.x() - std::sin(a) * p.y());
    moved.positions[3 * v + 1] = std::sin(a) * p.x() + std::cos(a) * p.y();
  }
  return moved;
}

// Ceres' cost and gradient of the whole problem at its positions.
std::pair<double, std::vector<double>> CostAndGradient(
    ceres::Problem& problem) {
  double cost = 0;
  std::vector<double> gradient;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, &gradient,
                   nullptr);
  return {cost, gradient};
}

TEST(ShapeEnergy, SetReferenceGivesTheEnergyOfAProblemBuiltOnThatReference) {
  // Moving the reference of a built problem must give, term for term, the
  // problem AddTo builds on the new reference: same cost, same gradient.
  const Mesh torus = Torus(3, 1, 16, 8).mesh;
  TargetField targets = MeshCurvatureTargets(torus);
  ClampCurvature(targets, -0.2, 0.8);
  const Mesh reference = Deformed(torus, 1.2, 0.3);
  const Mesh at = Deformed(torus, 1.1, -0.2);
  for (const MetricTerm metric :
       {MetricTerm::kConformal, MetricTerm::kIsometric}) {
    for (const JacobianMode mode :
         {JacobianMode::kAnalytic, JacobianMode::kNumeric}) {
      ShapeEnergyOptions options;
      options.metric = metric;
      options.jacobian = mode;
      const ShapeEnergy energy(torus, {targets}, options);
      std::vector<double> moved_x = at.positions, built_x = at.positions;
      ceres::Problem moved, built;
      const EnergyBlocks moved_blocks =
          energy.AddTo(moved, moved_x.data(), torus, true, 1);
      energy.AddTo(built, built_x.data(), reference, true, 0.5);
      const auto [before, unused] = CostAndGradient(moved);
      ASSERT_TRUE(energy.SetReference(moved_blocks, reference, 0.5));
      const auto [moved_cost, moved_gradient] = CostAndGradient(moved);
      const auto [built_cost, built_gradient] = CostAndGradient(built);
      EXPECT_GT(std::abs(before - built_cost), 1e-3 * built_cost);
      EXPECT_NEAR(moved_cost, built_cost, 1e-12 * built_cost);
      ASSERT_EQ(moved_gradient.size(), built_gradient.size());
      double largest = 0, difference = 0;
      for (std::size_t i = 0; i < built_gradient.size(); ++i) {
        largest = std::max(largest, std::abs(built_gradient[i]));
        difference = std::max(difference,
                              std::abs(moved_gradient[i] - built_gradient[i]));
      }
      EXPECT_LT(difference, 1e-9 * largest);
      // Moved to the point it is at, the energy jumps by what SetReference
      // reports: what a solve's constant cost must take up.
      Mesh here = torus;
      here.positions = moved_x;
      double change = 0;
      ASSERT_TRUE(energy.SetReference(moved_blocks, here, 0.5, &change));
      const double at_here = CostAndGradient(moved).first;
      EXPECT_GT(std::abs(change), 1e-3 * built_cost);
      EXPECT_NEAR(at_here - moved_cost, change, 1e-10 * built_cost);
    }
  }
}

// A flat sheet over [−1, 1]² folded along x = 0 by `degrees`.
Mesh FoldedSheet(double degrees) {
  Mesh sheet = HeightField(GaussianBump(0, 1), 1, 8).mesh;  // flat
  const double turn = degrees * kPi / 180;
  for (int v = 0; v < sheet.num_vertices(); ++v) {
    const double x = sheet.vertex(v).x();
    if (x <= 1e-12) continue;
    sheet.positions[3 * v] = x * std::cos(turn);
    sheet.positions[3 * v + 2] = x * std::sin(turn);
  }
  return sheet;
}

TEST(ShapeEnergy, TheCreaseLimitIsWhereTheSanityCountsANewCrease) {
  const double degree = kPi / 180;
  EXPECT_DOUBLE_EQ(CreaseLimit(0), kCreaseDegrees * degree);
  EXPECT_DOUBLE_EQ(CreaseLimit(30 * degree), 70 * degree);
  EXPECT_DOUBLE_EQ(CreaseLimit(170 * degree), kPi);
  // A sheet folded by 30°: 70° on the fold, 50° on the flat edges, none on
  // the border; all π (no limit) without the barrier.
  const Mesh sheet = FoldedSheet(30);
  const MeshTopology topology = BuildTopology(sheet);
  ShapeEnergyOptions options;
  for (const bool on : {true, false}) {
    options.crease_barrier = on;
    const ShapeEnergy energy(sheet, {MeshCurvatureTargets(sheet)}, options);
    std::set<long> limits;
    for (int e = 0; e < topology.num_edges(); ++e) {
      const double limit = energy.crease_limits()[e];
      if (topology.edges[e].is_boundary() || !on)
        EXPECT_EQ(limit, kPi);
      else
        limits.insert(std::lround(limit / degree));
    }
    const std::set<long> expected =
        on ? std::set<long>{50, 70} : std::set<long>{};
    EXPECT_EQ(limits, expected);
  }
}

TEST(ShapeEnergy, SetReferenceCountsTheHingeBarriersInTheCostChange) {
  // Folded by 125°, the sheet's fold limit is 150° and its barrier starts at
  // 120°: it pushes already. A reference folded by 145° moves the limit to
  // 155° (10° past its bend), so the barrier's cost at that shape changes,
  // and the change SetReference reports must hold it.
  const Mesh input = FoldedSheet(125);
  const Mesh further = FoldedSheet(145);
  const ShapeEnergy energy(input, {MeshCurvatureTargets(input)});
  std::vector<double> x = further.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  ASSERT_FALSE(blocks.Of("hinge_barrier").empty());
  const double hinges_before = BlocksCost(problem, blocks.Of("hinge_barrier"));
  const double before = CostAndGradient(problem).first;
  double change = 0;
  ASSERT_TRUE(energy.SetReference(blocks, further, 1, &change));
  const double hinges_after = BlocksCost(problem, blocks.Of("hinge_barrier"));
  EXPECT_GT(hinges_before - hinges_after, 1e-3 * hinges_before);
  EXPECT_NEAR(CostAndGradient(problem).first - before, change, 1e-10 * before);
}

TEST(ShapeEnergy, EveryTermsJacobiansMatchNumericDifferentiation) {
  // Every term of the list, as ShapeEnergy builds it, on a fold whose hinge
  // barriers push and whose targets are unmet, at a shape off the
  // reference, with floors at the sheet's own 45° corners so that the
  // stretch makes the angle barrier push: each block's Jacobian against
  // numeric differentiation, and every term that carries energy has blocks
  // that cost here.
  const Mesh input = FoldedSheet(125);
  TargetField targets = MeshCurvatureTargets(input);
  ClampCurvature(targets, -0.2, 0.2);
  ShapeEnergyOptions options;
  options.floor_angle_degrees = 55;
  for (const auto& term : EnergyTermList()) {  // a term off by default too
    const EnergyTerm::WeightOption w = term->weight_option();
    if (w.name != nullptr && options.*w.member == 0) options.*w.member = 1;
  }
  const ShapeEnergy energy(input, {targets}, options);
  const Mesh at = FoldedSheet(140);
  std::vector<double> x = Deformed(at, 1.05, 0.1).positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  ASSERT_EQ(blocks.terms.size(), EnergyTermList().size());
  for (const EnergyBlocks::Term& term : blocks.terms) {
    SCOPED_TRACE(term.term->name());
    if (!term.term->carries_energy()) continue;
    const auto& ids = term.blocks->ids;
    ASSERT_FALSE(ids.empty());
    EXPECT_GT(BlocksCost(problem, ids), 0);
    const std::size_t stride = std::max<std::size_t>(1, ids.size() / 40);
    for (std::size_t i = 0; i < ids.size(); i += stride) {
      std::vector<double*> parameters;
      problem.GetParameterBlocksForResidualBlock(ids[i], &parameters);
      EXPECT_LE(
          testing::JacobianError(
              *problem.GetCostFunctionForResidualBlock(ids[i]), parameters),
          1e-6)
          << "block " << i;
    }
  }
}

TEST(ShapeEnergy, SetReferenceRefusesAReferenceThatNeedsOtherHingeBarriers) {
  // A flat sheet has no edge near its fold limit; folded by 120° along
  // x = 0, the edges of the fold are within 60° of it and would get hinge
  // barriers: that needs a new problem, and nothing may change. (The crease
  // barrier, off here, gives every edge a barrier from the start.)
  const Mesh sheet =
      HeightField(GaussianBump(0, 1), 1, 8).mesh;  // flat: height 0
  ShapeEnergyOptions options;
  options.crease_barrier = false;
  const ShapeEnergy energy(sheet, {MeshCurvatureTargets(sheet)}, options);
  Mesh folded = sheet;
  const double turn = 2 * kPi / 3;
  for (int v = 0; v < sheet.num_vertices(); ++v) {
    const double x = sheet.vertex(v).x();
    if (x <= 1e-12) continue;
    folded.positions[3 * v] = x * std::cos(turn);
    folded.positions[3 * v + 2] = x * std::sin(turn);
  }
  std::vector<double> x = folded.positions;
  ceres::Problem problem;
  const EnergyBlocks blocks = energy.AddTo(problem, x.data());
  EXPECT_TRUE(blocks.Of("hinge_barrier").empty());
  const auto [before, unused] = CostAndGradient(problem);
  EXPECT_FALSE(energy.SetReference(blocks, folded));
  EXPECT_EQ(CostAndGradient(problem).first, before);
  std::vector<double> y = folded.positions;
  ceres::Problem on_folded;
  EXPECT_FALSE(
      energy.AddTo(on_folded, y.data(), folded).Of("hinge_barrier").empty());
  Mesh shifted = sheet;
  for (double& value : shifted.positions) value += 0.01;
  EXPECT_TRUE(energy.SetReference(blocks, shifted));
  const Mesh other = Icosphere(1, 1).mesh;
  EXPECT_THROW(energy.SetReference(blocks, other), InvalidInputError);
  EXPECT_THROW(energy.SetReference(EnergyBlocks{}, sheet), InvalidInputError);
}

TEST(ShapeEnergy, RefusesWhatDoesNotFit) {
  const Mesh sphere = Icosphere(1, 1).mesh;
  const Mesh other = Icosphere(2, 1).mesh;
  EXPECT_THROW(ShapeEnergy(sphere, {}), InvalidInputError);
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(other)}),
               InvalidInputError);
  ShapeEnergyOptions negative;
  negative.metric_weight = -1;
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(sphere)}, negative),
               InvalidInputError);
  ShapeEnergyOptions barrier;
  barrier.angle_barrier_weight = -1;
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(sphere)}, barrier),
               InvalidInputError);
  ShapeEnergyOptions fold;
  fold.fold_angle_degrees = 180;
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(sphere)}, fold),
               InvalidInputError);
  ShapeEnergyOptions floor;
  floor.floor_angle_degrees = 60;
  EXPECT_THROW(ShapeEnergy(sphere, {MeshCurvatureTargets(sphere)}, floor),
               InvalidInputError);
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
