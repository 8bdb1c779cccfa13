// The solve on several levels: the hierarchy, the coarse targets, carrying
// a coarse solution down, and the whole coarse-to-fine reconstruction.
#include "cdsp/solver/multilevel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/solver/process_memory.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/shape_energy.h"

namespace cdsp {
namespace {

std::vector<CurvatureField> FieldsAt(const Mesh& mesh,
                                     const MultiScaleTargets& targets) {
  const MeshTopology topology = BuildTopology(mesh);
  std::vector<CurvatureField> fields;
  for (const TargetField& t : targets)
    fields.push_back(ComputeCurvatureField(
        mesh, topology, BuildRegions(mesh, topology, t.radius)));
  return fields;
}

TEST(Multilevel, LevelCountFollowsTheMeshSize) {
  ReconstructionOptions options;  // levels 0: the size decides
  EXPECT_EQ(LevelCount(37706, options), 1);
  EXPECT_EQ(LevelCount(50000, options), 1);
  EXPECT_EQ(LevelCount(50001, options), 2);
  EXPECT_EQ(LevelCount(64000, options), 2);
  EXPECT_EQ(LevelCount(64001, options), 3);
  EXPECT_EQ(LevelCount(133388, options), 3);
  EXPECT_EQ(LevelCount(339338, options), 3);
  EXPECT_EQ(LevelCount(512000, options), 3);
  EXPECT_EQ(LevelCount(512001, options), 4);
  EXPECT_EQ(LevelCount(1018010, options), 4);
  options.single_level_vertices = 0;
  EXPECT_EQ(LevelCount(8000, options), 1);
  EXPECT_EQ(LevelCount(8001, options), 2);
  EXPECT_EQ(LevelCount(64000, options), 2);
  EXPECT_EQ(LevelCount(64001, options), 3);
  options.levels = 2;
  EXPECT_EQ(LevelCount(1000, options), 2);
  options.levels = 1;
  EXPECT_EQ(LevelCount(1018010, options), 1);
}

TEST(Multilevel, LevelSizesAreGeometricAndNeverAboveTheRatio) {
  EXPECT_EQ(LevelSizes(339338, 30000, 1), std::vector<int>{339338});
  const std::vector<int> three = LevelSizes(339338, 30000, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[2], 30000);
  EXPECT_NEAR(three[1], std::sqrt(339338.0 * 30000), 1);
  // An explicit count on a mesh near the coarsest: 8 times per level.
  const std::vector<int> small = LevelSizes(37706, 30000, 2);
  EXPECT_EQ(small[1], static_cast<int>(std::lround(37706 / 8.0)));
}

TEST(Multilevel, DecimationKeepsVerticesWhereTheyWere) {
  const Mesh sphere = Icosphere(4, 1).mesh;
  const DecimatedMesh coarse = DecimateKeeping(sphere, 400);
  EXPECT_EQ(coarse.mesh.num_vertices(), 400);
  ASSERT_EQ(coarse.kept.size(), 400u);
  ASSERT_EQ(static_cast<int>(coarse.cluster.size()), sphere.num_vertices());
  for (int c = 0; c < coarse.mesh.num_vertices(); ++c) {
    EXPECT_EQ(coarse.mesh.vertex(c), sphere.vertex(coarse.kept[c]));
    EXPECT_EQ(coarse.cluster[coarse.kept[c]], c);
  }
  // Every vertex has a coarse vertex, near it: clusters are local.
  const double edge = AverageOneRingRadius(sphere, BuildTopology(sphere));
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    ASSERT_GE(coarse.cluster[v], 0);
    ASSERT_LT(coarse.cluster[v], 400);
    EXPECT_LT((sphere.vertex(v) - coarse.mesh.vertex(coarse.cluster[v])).norm(),
              6 * edge);
  }
}

TEST(Multilevel, CoarseTargetsAskTheChangeTheFineTargetsAsk) {
  const Mesh sphere = Icosphere(4, 1).mesh;
  const DecimatedMesh coarse = DecimateKeeping(sphere, 400);
  const MultiScaleTargets unchanged = {MeshCurvatureTargets(sphere)};
  const std::vector<CurvatureField> fine = FieldsAt(sphere, unchanged);
  const std::vector<CurvatureField> original = FieldsAt(coarse.mesh, unchanged);
  const std::vector<double>& areas = fine[0].area;
  // Nothing asked: the coarse mesh's own curvatures.
  MultiScaleTargets same =
      CoarseTargets(unchanged, fine, areas, coarse.cluster, original);
  ASSERT_EQ(same[0].size(), 400);
  for (int c = 0; c < 400; ++c) {
    EXPECT_DOUBLE_EQ(same[0].k1[c], original[0].k1[c]);
    EXPECT_EQ(same[0].mask[c], kTargetK1 | kTargetK2);
  }
  // κ1 raised by 0.3 in the upper half, κ2 asked nothing there: the
  // coarse clusters of the upper half are asked +0.3 of κ1 and nothing of
  // κ2; a cluster across the border, a share of it.
  MultiScaleTargets raised = unchanged;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (sphere.vertex(v).z() <= 0) continue;
    raised[0].k1[v] += 0.3;
    raised[0].mask[v] = kTargetK1;
  }
  const MultiScaleTargets asked =
      CoarseTargets(raised, fine, areas, coarse.cluster, original);
  int upper = 0;
  for (int c = 0; c < 400; ++c) {
    const double change = asked[0].k1[c] - original[0].k1[c];
    EXPECT_GE(change, -1e-12);
    EXPECT_LE(change, 0.3 + 1e-12);
    if (coarse.mesh.vertex(c).z() > 0.2) {
      ++upper;
      EXPECT_NEAR(change, 0.3, 1e-12);
      EXPECT_EQ(asked[0].mask[c], kTargetK1);
    }
    if (coarse.mesh.vertex(c).z() < -0.2) {
      EXPECT_EQ(change, 0);
      EXPECT_EQ(asked[0].mask[c], kTargetK1 | kTargetK2);
    }
  }
  EXPECT_GT(upper, 100);
}

TEST(Multilevel, CarryingDownMovesWithTheCoarseMeshAndKeepsFixedVertices) {
  const Mesh sphere = Icosphere(4, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  const DecimatedMesh coarse = DecimateKeeping(sphere, 400);
  std::vector<bool> none(sphere.num_vertices(), false);
  // A translation of the coarse mesh translates every fine vertex.
  std::vector<double> moved = coarse.mesh.positions;
  for (std::size_t i = 0; i < moved.size(); i += 3) moved[i] += 0.25;
  const std::vector<double> carried =
      CarryDown(sphere, topology, coarse, moved, none);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    EXPECT_NEAR(carried[3 * v] - sphere.positions[3 * v], 0.25, 1e-8);
    EXPECT_NEAR(carried[3 * v + 1], sphere.positions[3 * v + 1], 1e-8);
  }
  // A smooth coarse deformation (a stretch along z) stays near the same
  // stretch of the fine mesh, and the fixed vertices do not move at all.
  std::vector<double> stretched = coarse.mesh.positions;
  for (std::size_t i = 2; i < stretched.size(); i += 3) stretched[i] *= 1.2;
  std::vector<bool> fixed(sphere.num_vertices(), false);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    fixed[v] = sphere.vertex(v).z() < -0.9;
  const std::vector<double> bent =
      CarryDown(sphere, topology, coarse, stretched, fixed);
  const double edge = AverageOneRingRadius(sphere, topology);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(bent[3 * v + 2], sphere.positions[3 * v + 2]);
      continue;
    }
    // Near the fixed cap the stretch is held back, as it should be.
    if (sphere.vertex(v).z() < -0.5) continue;
    EXPECT_NEAR(bent[3 * v + 2], 1.2 * sphere.positions[3 * v + 2], 0.1 * edge);
  }
}

TEST(Multilevel, PullingBackLeavesNoCornerPastTheWallAndTouchesLittleElse) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const ShapeEnergy energy(sphere, {MeshCurvatureTargets(sphere)});
  std::vector<bool> none(sphere.num_vertices(), false);
  // One vertex moved onto a neighbour: its two faces with that neighbour
  // collapse; every other vertex moved a little (a rescaling).
  std::vector<double> positions = sphere.positions;
  for (std::size_t i = 0; i < positions.size(); ++i) positions[i] *= 1.01;
  const int v = sphere.faces[0][0], neighbour = sphere.faces[0][1];
  for (int k = 0; k < 3; ++k)
    positions[3 * v + k] = positions[3 * neighbour + k];
  std::vector<double> valid = positions;
  const int pulled = PullBackToValid(energy, none, valid);
  EXPECT_GT(pulled, 0);
  EXPECT_LT(pulled, 30);
  Mesh shape = sphere;
  shape.positions = valid;
  for (int f = 0; f < shape.num_faces(); ++f) {
    EXPECT_FALSE(IsZeroAreaFace(shape, f));
    for (int j = 0; j < 3; ++j) {
      const auto& face = shape.faces[f];
      EXPECT_GE(std::sin(CornerAngle(shape.vertex(face[j]),
                                     shape.vertex(face[(j + 1) % 3]),
                                     shape.vertex(face[(j + 2) % 3]))),
                std::sin(energy.sliver_angles()[f][j]));
    }
  }
  int unchanged = 0;
  for (std::size_t i = 0; i < positions.size(); ++i)
    unchanged += valid[i] == positions[i];
  EXPECT_GT(unchanged, static_cast<int>(positions.size()) - 90);
  // A valid shape is left as it is.
  std::vector<double> again = valid;
  EXPECT_EQ(PullBackToValid(energy, none, again), 0);
  EXPECT_EQ(again, valid);
}

TEST(Multilevel, SmoothingACarriedShapeTakesOutNoiseAndKeepsAShapeThatMeetsItsTargets) {
  // The targets are a sphere 1.2 times as large; the carried shape that
  // sphere with every vertex pushed in or out by a fifth of an edge, as a
  // coarse solution's noise rides along a carry.
  const Mesh sphere = Icosphere(4, 1).mesh;
  TargetField t = MeshCurvatureTargets(sphere);
  ScaleCurvature(t, 1 / 1.2);
  const ShapeEnergy energy(sphere, {t});
  const std::vector<bool> none(sphere.num_vertices(), false);
  const double edge = AverageOneRingRadius(sphere, BuildTopology(sphere));
  std::vector<double> larger = sphere.positions;
  for (double& x : larger) x *= 1.2;
  std::vector<double> noisy = larger;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k)
      noisy[3 * v + k] *= 1 + (v % 2 == 0 ? 0.2 : -0.2) * edge / 1.2;
  const double before = energy.Evaluate(noisy.data()).overall.sigma();
  std::vector<double> smoothed = noisy;
  const int rounds = SmoothCarriedShape(energy, none, smoothed);
  const double after = energy.Evaluate(smoothed.data()).overall.sigma();
  EXPECT_GT(rounds, 0);
  EXPECT_LT(before, 0.5);
  EXPECT_GT(after, 0.9);
  // Still the larger sphere, not shrunk back toward the mesh.
  double radius = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    radius += std::sqrt(smoothed[3 * v] * smoothed[3 * v] +
                        smoothed[3 * v + 1] * smoothed[3 * v + 1] +
                        smoothed[3 * v + 2] * smoothed[3 * v + 2]);
  EXPECT_NEAR(radius / sphere.num_vertices(), 1.2, 0.02);
  // A carried shape that already meets its targets is left as it is.
  std::vector<double> kept = larger;
  EXPECT_EQ(SmoothCarriedShape(energy, none, kept), 0);
  EXPECT_EQ(kept, larger);
  // One with a collapsed face (no σ of its own) takes any smoothing rather
  // than failing; PullBackToValid mends what is left.
  std::vector<double> collapsed = noisy;
  const int v = sphere.faces[0][0], neighbour = sphere.faces[0][1];
  for (int k = 0; k < 3; ++k)
    collapsed[3 * v + k] = collapsed[3 * neighbour + k];
  EXPECT_THROW(energy.Evaluate(collapsed.data()), DegenerateGeometryError);
  EXPECT_GT(SmoothCarriedShape(energy, none, collapsed), 0);
}

// An ellipsoid asked for less curvature the higher it is (κ × 1 at the
// bottom to κ × 0.7 at the top: an edit at the scale of the shape, which
// the coarse levels can make), with a bottom cap fixed.
struct HalfScaled {
  Mesh mesh = Ellipsoid(4, 1, 0.8, 0.6).mesh;
  std::vector<bool> fixed;
  MultiScaleTargets targets;
  HalfScaled() {
    fixed.assign(mesh.num_vertices(), false);
    TargetField t = MeshCurvatureTargets(mesh);
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const double z = mesh.vertex(v).z() / 0.6;
      fixed[v] = z < -0.8;
      t.k1[v] *= 0.85 - 0.15 * z;
      t.k2[v] *= 0.85 - 0.15 * z;
    }
    targets = {t};
  }
};

TEST(Multilevel, TwoLevelsReachTheOneLevelSigmaAndKeepTheFixedVertices) {
  const HalfScaled c;
  ReconstructionOptions options;
  const ReconstructionResult one =
      Reconstruct(c.mesh, c.targets, c.fixed, options);
  options.levels = 2;
  options.coarsest_vertices = 320;
  std::vector<ProgressEvent> events;
  options.progress = [&](const ProgressEvent& e) {
    if (e.outer) events.push_back(e);
  };
  const ReconstructionResult two =
      Reconstruct(c.mesh, c.targets, c.fixed, options);
  // Here better than one level, in fewer fine iterations: the coarse level
  // makes the slow part of the evolution.
  EXPECT_GT(two.report.sigma, one.report.sigma);
  for (int v = 0; v < c.mesh.num_vertices(); ++v) {
    if (!c.fixed[v]) continue;
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(two.mesh.positions[3 * v + k], c.mesh.positions[3 * v + k]);
  }
  ASSERT_EQ(two.report.levels.size(), 2u);
  const LevelReport& coarse = two.report.levels[0];
  const LevelReport& fine = two.report.levels[1];
  EXPECT_EQ(coarse.vertices, 320);
  EXPECT_EQ(fine.vertices, c.mesh.num_vertices());
  EXPECT_EQ(coarse.start_sigma, 0);
  EXPECT_FALSE(coarse.start_kept);
  EXPECT_EQ(coarse.pulled_back, 0);
  // The coarse solution is a start far better than the input...
  EXPECT_GT(fine.start_sigma, 0.5);
  EXPECT_TRUE(fine.start_kept);
  EXPECT_LT(fine.pulled_back, c.mesh.num_vertices() / 10);
  EXPECT_EQ(fine.sigma, two.report.sigma);
  EXPECT_EQ(two.report.initial_sigma, fine.start_sigma);
  // ...and the report's work is both levels'.
  EXPECT_EQ(two.report.lm_iterations,
            coarse.lm_iterations + fine.lm_iterations);
  EXPECT_EQ(two.report.factorizations,
            coarse.factorizations + fine.factorizations);
  EXPECT_EQ(two.report.outer_iterations, fine.outer_iterations);
  // Progress tells the level.
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().level, 0);
  EXPECT_EQ(events.front().levels, 2);
  EXPECT_EQ(events.front().level_vertices, 320);
  EXPECT_EQ(events.back().level, 1);
  EXPECT_EQ(events.back().level_vertices, c.mesh.num_vertices());
  // The time left: none at a level's first outer iteration; on the coarse
  // level, at least the fine level's share of it.
  int estimates = 0;
  for (const ProgressEvent& e : events) {
    if (e.outer_iteration == 0) {
      EXPECT_EQ(e.seconds_left, -1);
    }
    if (e.seconds_left < 0) continue;
    ++estimates;
    EXPECT_TRUE(std::isfinite(e.seconds_left));
    if (e.level == 0) {
      EXPECT_GT(e.seconds_left, 0);
    }
  }
  EXPECT_GT(estimates, 2);
  // The default, one level, has no level list.
  EXPECT_TRUE(one.report.levels.empty());
}

TEST(Multilevel, ThreeLevelsAndTwoScalesAtOnce) {
  const HalfScaled c;
  const MeshTopology topology = BuildTopology(c.mesh);
  TargetField coarse_scale = TargetsFromField(ComputeCurvatureField(
      c.mesh, topology,
      BuildRegions(c.mesh, topology,
                   3 * AverageOneRingRadius(c.mesh, topology))));
  ScaleCurvature(coarse_scale, 0.9);
  MultiScaleTargets targets = c.targets;
  targets.push_back(coarse_scale);
  ReconstructionOptions options;
  options.levels = 3;
  options.coarsest_vertices = 100;
  const ReconstructionResult result =
      Reconstruct(c.mesh, targets, c.fixed, options);
  ASSERT_EQ(result.report.levels.size(), 3u);
  EXPECT_GT(result.report.levels[1].vertices, 100);
  EXPECT_LT(result.report.levels[1].vertices, c.mesh.num_vertices());
  ASSERT_EQ(result.report.sigma_per_scale.size(), 2u);
  EXPECT_GT(result.report.sigma_per_scale[0], 0.5);
  EXPECT_GT(result.report.sigma_per_scale[1], 0.5);
}

TEST(Multilevel, AnInterruptDuringACoarseLevelStillGivesAFineShape) {
  const HalfScaled c;
  ReconstructionOptions options;
  options.levels = 2;
  options.coarsest_vertices = 320;
  int outer_events = 0;
  options.progress = [&](const ProgressEvent& e) { outer_events += e.outer; };
  options.interrupted = [&] { return outer_events >= 2; };
  const ReconstructionResult stopped =
      Reconstruct(c.mesh, c.targets, c.fixed, options);
  EXPECT_TRUE(stopped.report.interrupted);
  // The coarse level's two outer iterations, carried to the input: no
  // fine solve, yet a shape on its way.
  ASSERT_EQ(stopped.report.levels.size(), 2u);
  EXPECT_EQ(stopped.report.levels[0].vertices, 320);
  EXPECT_EQ(stopped.report.levels[0].outer_iterations, 2);
  EXPECT_EQ(stopped.report.levels[1].outer_iterations, 0);
  EXPECT_EQ(stopped.report.outer_iterations, 0);
  EXPECT_GT(stopped.report.sigma, 0);
  EXPECT_EQ(stopped.report.sigma, stopped.report.initial_sigma);
  EXPECT_NE(stopped.mesh.positions, c.mesh.positions);
}

TEST(Multilevel, TheTimeLeftIsFiniteWhenNoGainEndsTheEvolution) {
  // min_sigma_gain 0: only the iteration limit ends it, which is what the
  // estimate then counts.
  const Mesh sphere = Icosphere(3, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  SetCurvature(targets, 0.5);
  ReconstructionOptions options;
  options.min_sigma_gain = 0;
  options.max_outer_iterations = 5;
  std::vector<ProgressEvent> events;
  options.progress = [&](const ProgressEvent& e) {
    if (e.outer) events.push_back(e);
  };
  Reconstruct(sphere, {targets}, std::vector<bool>(sphere.num_vertices()),
              options);
  ASSERT_EQ(events.size(), 5u);
  for (const ProgressEvent& e : events) {
    if (e.outer_iteration == 0 || e.seconds_left < 0) continue;
    EXPECT_TRUE(std::isfinite(e.seconds_left));
    // At most the outer iterations left at the pace so far.
    EXPECT_LE(
        e.seconds_left,
        (4 - e.outer_iteration) * e.seconds / (e.outer_iteration + 1) + 1e-9);
  }
  // Three outer iterations are left after the second: time is left.
  EXPECT_GT(events[1].seconds_left, 0);
  EXPECT_EQ(events.back().seconds_left, 0);
}

TEST(Multilevel, TheAutoLinearSolverFallsBackToConjugateGradients) {
  // The memory estimates count what the process holds, which differs from
  // run to run (by more than a small mesh's factor under
  // AddressSanitizer): the choice is checked where it cannot depend on
  // that, at a limit nothing fits and at none.
  const Mesh sphere = Icosphere(5, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  SetCurvature(targets, 0.5);
  const std::vector<bool> none(sphere.num_vertices(), false);
  ReconstructionOptions options;
  options.max_outer_iterations = 1;
  options.max_lm_iterations = 1;
  options.levels = 2;
  options.coarsest_vertices = 640;
  auto message = [&](LinearSolver solver) {
    options.linear_solver = solver;
    options.memory_limit_mb = 1;
    try {
      Reconstruct(sphere, {targets}, none, options);
    } catch (const InsufficientMemoryError& e) {
      return std::string(e.what());
    }
    return std::string("no refusal");
  };
  // Sparse Cholesky alone refuses with its factor; auto tries conjugate
  // gradients after it, and refuses only when they do not fit either.
  EXPECT_NE(message(LinearSolver::kSparseCholesky).find("factor non-zeros"),
            std::string::npos);
  EXPECT_NE(message(LinearSolver::kAuto).find("conjugate gradients"),
            std::string::npos);
  options.linear_solver = LinearSolver::kAuto;
  options.memory_limit_mb = 0;
  const ReconstructionReport fits =
      Reconstruct(sphere, {targets}, none, options).report;
  ASSERT_EQ(fits.levels.size(), 2u);
  for (const LevelReport& level : fits.levels) {
    EXPECT_EQ(level.linear_solver, LinearSolver::kSparseCholesky);
    EXPECT_GT(level.factorizations, 0);
  }
  options.linear_solver = LinearSolver::kConjugateGradients;
  const ReconstructionReport cgnr =
      Reconstruct(sphere, {targets}, none, options).report;
  EXPECT_EQ(cgnr.linear_solver, LinearSolver::kConjugateGradients);
  EXPECT_EQ(cgnr.factorizations, 0);
  EXPECT_GT(cgnr.sigma, 0);
}

TEST(Multilevel, AutoGivesSparseCholeskyHalfTheMachineWithoutALimit) {
  EXPECT_EQ(AutoCholeskyLimitMb(1000, 8000, 2000), 1000);  // the limit
  EXPECT_EQ(AutoCholeskyLimitMb(0, 8000, 2000), 5000);
  EXPECT_EQ(AutoCholeskyLimitMb(0, 0, 2000), 0);  // unknown: no limit
}

}  // namespace
}  // namespace cdsp
