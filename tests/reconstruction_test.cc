// The reconstruction solver on shapes whose answer is known.
#include "cdsp/solver/reconstruction.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_statistics.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

std::vector<bool> NoneFixed(const Mesh& mesh) {
  return std::vector<bool>(mesh.num_vertices(), false);
}

// The vertices with y below `y` (the elephant's feet below −0.45).
std::vector<bool> FixedBelowY(const Mesh& mesh, double y) {
  std::vector<bool> fixed(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    fixed[v] = mesh.vertex(v).y() < y;
  return fixed;
}

double TotalArea(const Mesh& mesh) {
  return ComputeMeshStatistics(mesh).total_area;
}

// Twice the mesh's κ1, κ2 kept: an edit the metric evolution crawls on.
TargetField TwiceK1(const Mesh& mesh) {
  TargetField targets = MeshCurvatureTargets(mesh);
  ScaleCurvature(targets, 2, {Which::kK1});
  return targets;
}

// An ellipsoid asked for twice its κ1, with one vertex fixed (its place, as
// the displacement term has it anyway), solved on one thread.
struct EllipsoidTwiceK1 {
  Mesh mesh = Ellipsoid(3, 1, 0.8, 0.6).mesh;
  TargetField targets = TwiceK1(mesh);
  std::vector<bool> fixed = FirstVertexFixed(mesh);
  ReconstructionOptions options = OneThread();

  ReconstructionResult Solve() const {
    return Reconstruct(mesh, {targets}, fixed, options);
  }

  static std::vector<bool> FirstVertexFixed(const Mesh& mesh) {
    std::vector<bool> fixed(mesh.num_vertices(), false);
    fixed[0] = true;
    return fixed;
  }
  static ReconstructionOptions OneThread() {
    ReconstructionOptions options;
    options.threads = 1;
    return options;
  }
};

TEST(Reconstruct, SphereWithConstantCurvatureTakesItsRadius) {
  // κ → 1/2 on a unit sphere: a sphere of radius 2. The estimator's own
  // bias on this mesh (≈1% at the valence-5 vertices) bounds how exactly.
  const Mesh sphere = Icosphere(3, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  SetCurvature(targets, 0.5);
  const ReconstructionResult result =
      Reconstruct(sphere, {targets}, NoneFixed(sphere));
  double radius = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    radius += result.mesh.vertex(v).norm() / sphere.num_vertices();
  EXPECT_NEAR(radius, 2, 0.02);
  EXPECT_GT(result.report.sigma, 0.999);
  EXPECT_LT(result.report.angle_change_rms_degrees,
            0.1);  // a sphere scaled, not reshaped
  EXPECT_EQ(result.report.flipped_faces, 0);
  double smallest = 180;
  for (const auto& f : sphere.faces)
    for (int j = 0; j < 3; ++j)
      smallest = std::min(smallest, CornerAngle(sphere.vertex(f[j]),
                                                sphere.vertex(f[(j + 1) % 3]),
                                                sphere.vertex(f[(j + 2) % 3])) *
                                        180 / M_PI);
  EXPECT_NEAR(result.report.smallest_angle_degrees, smallest, 0.2);
  // Every rejected step has one reason.
  EXPECT_EQ(result.report.rejected_lm_steps,
            result.report.rejected_by_guard +
                result.report.rejected_non_finite +
                result.report.rejected_cost_increase);
}

TEST(Reconstruct, HemisphereHalvedConformalKeepsAnglesIsometricKeepsArea) {
  // Paper Figure 4. Both meet the targets; the conformal term lets areas
  // grow and keeps the angles, the isometric one keeps lengths (so area)
  // and pays in angles. (A conformal solution need not be a uniform
  // scaling: caps of different opening are conformally equivalent, and
  // the displacement term favours the nearer one.)
  const Mesh hemisphere = Hemisphere(24, 1).mesh;
  TargetField targets = MeshCurvatureTargets(hemisphere);
  ScaleCurvature(targets, 0.5);
  // A softer metric than the default, so that both terms can meet the
  // targets and the difference between them shows.
  ReconstructionOptions conformal;
  conformal.metric = MetricTerm::kConformal;
  conformal.metric_weight = 100;
  ReconstructionOptions isometric = conformal;
  isometric.metric = MetricTerm::kIsometric;
  const ReconstructionResult a =
      Reconstruct(hemisphere, {targets}, NoneFixed(hemisphere), conformal);
  const ReconstructionResult b =
      Reconstruct(hemisphere, {targets}, NoneFixed(hemisphere), isometric);
  const double area = TotalArea(hemisphere);
  EXPECT_GT(a.report.sigma, 0.99);
  EXPECT_GT(b.report.sigma, 0.99);
  EXPECT_GT(TotalArea(a.mesh), 1.15 * area);          // measured 1.18
  EXPECT_LT(a.report.angle_change_rms_degrees, 1.5);  // measured 1.10
  // Measured 1.025: each solve keeps its reference's lengths, and the metric
  // evolution's fifteen short solves let them drift a little (1.002 with
  // four converged solves).
  EXPECT_NEAR(TotalArea(b.mesh), area, 0.04 * area);
  EXPECT_GT(b.report.angle_change_rms_degrees, 3);  // measured 7.4
}

TEST(Reconstruct, FlatteningABumpWithItsBoundaryFixed) {
  // κ1, κ2 → 0 on a Gaussian bump whose boundary is held: it flattens.
  const Mesh bump = HeightField(GaussianBump(0.3, 0.5), 1.5, 24).mesh;
  TargetField targets = MeshCurvatureTargets(bump);
  SetCurvature(targets, 0, {Which::kK1});
  SetCurvature(targets, 0, {Which::kK2});
  std::vector<bool> fixed(bump.num_vertices(), false);
  const MeshTopology topology = BuildTopology(bump);
  for (int v = 0; v < bump.num_vertices(); ++v)
    fixed[v] = topology.boundary_vertex[v];
  const ReconstructionResult result = Reconstruct(bump, {targets}, fixed);
  double before = 0, after = 0;
  for (int v = 0; v < bump.num_vertices(); ++v) {
    before = std::max(before, bump.vertex(v).z());
    after = std::max(after, result.mesh.vertex(v).z());
  }
  EXPECT_LT(after, 0.5 * before);
  EXPECT_GT(result.report.sigma, 0.5);
}

TEST(Reconstruct, ZeroMinimalCurvatureMakesACapCylinderLike) {
  // An elliptic cap z = −(a x² + b y²)/2 with a = 1.2 > b = 0.5: κ1 ≈ a
  // along x, κ2 ≈ b along y. κ2 → 0 straightens the y direction (the cap
  // becomes cylinder-like) while κ1 stays.
  HeightFunction cap;
  const double a = 1.2, b = 0.5;
  cap.value = [=](double x, double y) { return -(a * x * x + b * y * y) / 2; };
  cap.gradient = [=](double x, double y) {
    return Eigen::Vector2d(-a * x, -b * y);
  };
  cap.hessian = [=](double, double) {
    Eigen::Matrix2d h;
    h << -a, 0, 0, -b;
    return h;
  };
  const Mesh mesh = HeightField(cap, 0.6, 24).mesh;
  TargetField targets = MeshCurvatureTargets(mesh);
  SetCurvature(targets, 0, {Which::kK2});
  const ReconstructionResult result =
      Reconstruct(mesh, {targets}, NoneFixed(mesh));
  const MeshTopology topology = BuildTopology(mesh);
  const CurvatureField before =
      ComputeCurvatureField(mesh, topology, BuildRegions(mesh, topology, 0));
  const CurvatureField after = ComputeCurvatureField(
      result.mesh, topology, BuildRegions(mesh, topology, 0));
  double k1_before = 0, k1_after = 0, k2_before = 0, k2_after = 0;
  int interior = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (topology.boundary_vertex[v]) continue;
    k1_before += before.k1[v];
    k1_after += after.k1[v];
    k2_before += before.k2[v];
    k2_after += after.k2[v];
    ++interior;
  }
  EXPECT_LT(std::abs(k2_after), 0.2 * std::abs(k2_before));  // straightened
  EXPECT_NEAR(k1_after / interior, k1_before / interior,
              0.2 * k1_before / interior);  // kept
  EXPECT_GT(result.report.sigma, 0.8);
}

TEST(Reconstruct, FixedVerticesStayBitIdentical) {
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  TargetField targets = MeshCurvatureTargets(elephant);
  ScaleCurvature(targets, 0.7);
  std::vector<bool> fixed(elephant.num_vertices(), false);
  double low = 1e300;
  for (int v = 0; v < elephant.num_vertices(); ++v)
    low = std::min(low, elephant.vertex(v).y());
  int count = 0;
  for (int v = 0; v < elephant.num_vertices(); ++v) {
    fixed[v] = elephant.vertex(v).y() < low + 0.03;
    count += fixed[v];
  }
  ReconstructionOptions options;
  options.max_outer_iterations = 2;
  const ReconstructionResult result =
      Reconstruct(elephant, {targets}, fixed, options);
  ASSERT_GT(count, 10);
  EXPECT_EQ(result.report.fixed_vertices, count);
  for (int v = 0; v < elephant.num_vertices(); ++v) {
    if (!fixed[v]) continue;
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(result.mesh.positions[3 * v + c],
                elephant.positions[3 * v + c]);
  }
  EXPECT_NE(result.mesh.positions, elephant.positions);
  // σ never falls from one outer iteration to the next.
  const auto& sigmas = result.report.sigma_per_outer_iteration;
  for (std::size_t k = 1; k < sigmas.size(); ++k)
    EXPECT_GE(sigmas[k], sigmas[k - 1]);
}

TEST(Reconstruct, TargetsWhereEverythingIsFixedBoundSigma) {
  // A vertex whose faces' vertices are all fixed keeps its curvature, so
  // its target counts against σ whatever the solve does.
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  TargetField targets = MeshCurvatureTargets(elephant);
  ScaleCurvature(targets, 0.7);
  double low = 1e300;
  for (int v = 0; v < elephant.num_vertices(); ++v)
    low = std::min(low, elephant.vertex(v).y());
  const std::vector<bool> fixed = FixedBelowY(elephant, low + 0.12);
  std::vector<bool> stuck(elephant.num_vertices(), true);
  for (const auto& face : elephant.faces)
    for (int v : face)
      for (int u : face) stuck[v] = stuck[v] && fixed[u];
  const MeshTopology topology = BuildTopology(elephant);
  const CurvatureField original = ComputeCurvatureField(
      elephant, topology, BuildRegions(elephant, topology, 0));
  double unmet = 0, total = 0;
  int unreachable = 0;
  for (int v = 0; v < elephant.num_vertices(); ++v) {
    const double e =
        std::pow(0.3 * original.k1[v], 2) + std::pow(0.3 * original.k2[v], 2);
    total += original.area[v] * e;
    if (!stuck[v]) continue;
    unmet += original.area[v] * e;
    unreachable += (original.k1[v] != 0) + (original.k2[v] != 0);
  }
  ASSERT_GT(unreachable, 20);
  ReconstructionOptions options;
  options.max_outer_iterations = 3;
  options.fixed_targets = FixedTargets::kEdited;  // the fixed ones edited too
  const ReconstructionResult result =
      Reconstruct(elephant, {targets}, fixed, options);
  EXPECT_NEAR(result.report.sigma_bound, 1 - unmet / total, 1e-9);
  EXPECT_LT(result.report.sigma_bound, 0.99);
  EXPECT_EQ(result.report.unreachable_targets, unreachable);
  EXPECT_LE(result.report.sigma, result.report.sigma_bound);
  // Nothing fixed: every target can be met.
  int none = -1;
  EXPECT_EQ(ShapeEnergy(elephant, {targets})
                .BestScore(NoneFixed(elephant), &none)
                .overall.sigma(),
            1);
  EXPECT_EQ(none, 0);
}

TEST(Reconstruct, FixedVerticesKeepTheirOwnCurvaturesAsTargetsByDefault) {
  // κ × 0.7 at two scales with the elephant's feet fixed: by default each
  // fixed vertex's targets are its own curvatures at that scale, so every
  // target can be met; as edited, those under the feet cannot.
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  const MeshTopology topology = BuildTopology(elephant);
  double low = 1e300;
  for (int v = 0; v < elephant.num_vertices(); ++v)
    low = std::min(low, elephant.vertex(v).y());
  const std::vector<bool> fixed = FixedBelowY(elephant, low + 0.12);
  MultiScaleTargets given;
  std::vector<CurvatureField> original;
  for (const double radius : {0.0, 0.04}) {
    original.push_back(ComputeCurvatureField(
        elephant, topology, BuildRegions(elephant, topology, radius)));
    TargetField t = TargetsFromField(original.back());
    ScaleCurvature(t, 0.7);
    given.push_back(t);
  }
  ReconstructionOptions options;
  options.max_outer_iterations = 2;
  const ReconstructionResult kept =
      Reconstruct(elephant, given, fixed, options);
  ASSERT_EQ(kept.targets.size(), 2u);
  int fixed_count = 0;
  for (std::size_t s = 0; s < 2; ++s) {
    for (int v = 0; v < elephant.num_vertices(); ++v) {
      const TargetField& t = kept.targets[s];
      fixed_count += fixed[v];
      EXPECT_EQ(t.k1[v], fixed[v] ? original[s].k1[v] : given[s].k1[v]) << v;
      EXPECT_EQ(t.k2[v], fixed[v] ? original[s].k2[v] : given[s].k2[v]) << v;
    }
  }
  ASSERT_GT(fixed_count, 40);
  EXPECT_EQ(kept.report.unreachable_targets, 0);
  EXPECT_EQ(kept.report.sigma_bound, 1);
  options.fixed_targets = FixedTargets::kEdited;
  const ReconstructionResult edited =
      Reconstruct(elephant, given, fixed, options);
  EXPECT_EQ(edited.targets[1].k1, given[1].k1);
  EXPECT_GT(edited.report.unreachable_targets, 20);
  EXPECT_GT(kept.report.sigma, edited.report.sigma);
  // The targets a caller can see before solving are those the solve met.
  options.fixed_targets = FixedTargets::kOriginal;
  EXPECT_EQ(FixedTargetsOf(elephant, given, fixed, options)[0].k2,
            kept.targets[0].k2);
}

TEST(Reconstruct, ScansWithSliversKeepTheirSmallestAngleAboveTheWall) {
  // Two libcgal-demo scans whose inputs have corners far below 1°: a short
  // κ × 0.5 solve must improve σ, fold nothing, and leave no corner below
  // min(5°, half the input's smallest angle). The dragon's spikes hold
  // edges near their fold limits: without the hinge barrier every step
  // crossed one and was refused, and σ stayed at 0.207; with it eight
  // outer iterations (of a step each) reach 0.51 (and the default run
  // 0.99: docs/solver.md).
  const struct {
    const char* name;
    double sigma;
  } scans[] = {{"ChineseDragon-10kv.off", 0.4}, {"mannequin-devil.off", 0.7}};
  for (const auto& [name, bound] : scans) {
    SCOPED_TRACE(name);
    const Mesh scan = ReadMesh(testing::CgalMesh(name));
    double smallest = 180;
    for (const auto& f : scan.faces)
      for (int j = 0; j < 3; ++j)
        smallest = std::min(smallest, CornerAngle(scan.vertex(f[j]),
                                                  scan.vertex(f[(j + 1) % 3]),
                                                  scan.vertex(f[(j + 2) % 3])) *
                                          kDegreesPerRadian);
    ASSERT_LT(smallest, 1);
    TargetField targets = MeshCurvatureTargets(scan);
    ScaleCurvature(targets, 0.5);
    ReconstructionOptions options;
    options.max_outer_iterations = 8;
    const ReconstructionResult result =
        Reconstruct(scan, {targets}, NoneFixed(scan), options);
    EXPECT_GT(result.report.sigma, bound);
    EXPECT_EQ(result.report.flipped_faces, 0);
    EXPECT_EQ(result.report.sliver_faces, 0);
    EXPECT_GE(result.report.smallest_angle_degrees,
              std::min(5.0, smallest / 2));
  }
}

TEST(Reconstruct, ScalingTheMeshScalesTheResult) {
  // The default weights are free of the mesh's size: ×1000 in, ×1000 out.
  const Mesh sphere = Icosphere(2, 1).mesh;
  Mesh big = sphere;
  for (double& x : big.positions) x *= 1000;
  TargetField small_targets = MeshCurvatureTargets(sphere);
  ScaleCurvature(small_targets, 0.8, {Which::kK1});
  TargetField big_targets = MeshCurvatureTargets(big);
  ScaleCurvature(big_targets, 0.8, {Which::kK1});
  ReconstructionOptions options;
  options.threads = 1;
  const ReconstructionResult a =
      Reconstruct(sphere, {small_targets}, NoneFixed(sphere), options);
  const ReconstructionResult b =
      Reconstruct(big, {big_targets}, NoneFixed(big), options);
  EXPECT_NEAR(a.report.sigma, b.report.sigma, 1e-6);
  double worst = 0;
  for (std::size_t i = 0; i < sphere.positions.size(); ++i)
    worst = std::max(
        worst, std::abs(b.mesh.positions[i] / 1000 - a.mesh.positions[i]));
  EXPECT_LT(worst, 1e-6);
}

TEST(Reconstruct, OneThreadRunsAreIdenticalAndAnalyticMatchesNumeric) {
  const Mesh torus = Torus(3, 1, 20, 10).mesh;
  TargetField targets = MeshCurvatureTargets(torus);
  ClampCurvature(targets, -0.2, 0.8);
  ReconstructionOptions options;
  options.threads = 1;
  options.max_outer_iterations = 2;
  const ReconstructionResult first =
      Reconstruct(torus, {targets}, NoneFixed(torus), options);
  const ReconstructionResult second =
      Reconstruct(torus, {targets}, NoneFixed(torus), options);
  EXPECT_EQ(first.mesh.positions, second.mesh.positions);
  options.jacobian = JacobianMode::kNumeric;
  const ReconstructionResult numeric =
      Reconstruct(torus, {targets}, NoneFixed(torus), options);
  EXPECT_NEAR(numeric.report.sigma, first.report.sigma, 1e-4);
}

TEST(Reconstruct, TwoSolvesAtOnceMatchTwoInTurn) {
  // No hidden shared state: two different problems solved in two threads at
  // once give bit for bit what they give one after the other.
  const Mesh torus = Torus(3, 1, 20, 10).mesh;
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  TargetField torus_targets = MeshCurvatureTargets(torus);
  ClampCurvature(torus_targets, -0.2, 0.8);
  TargetField elephant_targets = MeshCurvatureTargets(elephant);
  ScaleCurvature(elephant_targets, 0.8);
  ReconstructionOptions options;
  options.threads = 1;
  options.max_outer_iterations = 2;
  options.max_lm_iterations = 8;
  auto solve_torus = [&] {
    return Reconstruct(torus, {torus_targets}, NoneFixed(torus), options);
  };
  auto solve_elephant = [&] {
    return Reconstruct(elephant, {elephant_targets}, NoneFixed(elephant),
                       options);
  };
  const ReconstructionResult torus_alone = solve_torus();
  const ReconstructionResult elephant_alone = solve_elephant();
  ReconstructionResult torus_together, elephant_together;
  std::thread other([&] { elephant_together = solve_elephant(); });
  torus_together = solve_torus();
  other.join();
  EXPECT_EQ(torus_together.mesh.positions, torus_alone.mesh.positions);
  EXPECT_EQ(elephant_together.mesh.positions, elephant_alone.mesh.positions);
  EXPECT_EQ(elephant_together.report.sigma, elephant_alone.report.sigma);
  EXPECT_GT(elephant_alone.report.sigma, 0.5);
}

TEST(Reconstruct, TheFirstTrustRadiusBoundsTheFirstStep) {
  // Ceres' LM at most triples the radius per accepted step, so after one
  // iteration it is at most 3 × the initial one; a smaller first radius
  // takes a shorter first step.
  const Mesh sphere = Icosphere(3, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  ScaleCurvature(targets, 0.5);
  auto first_step = [&](double radius, double* radius_after) {
    ReconstructionOptions options;
    options.max_outer_iterations = 1;
    options.max_lm_iterations = 1;
    options.initial_trust_radius = radius;
    options.inspect_solve = [&](const SolveInspection& inspection) {
      *radius_after = inspection.trust_region_radius;
    };
    double step = 0;
    options.progress = [&](const ProgressEvent& e) {
      if (!e.outer && e.lm_iteration == 1) step = e.step_norm;
    };
    Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
    return step;
  };
  double small_after = 0, large_after = 0;
  const double small = first_step(0.01, &small_after),
               large = first_step(1e4, &large_after);
  EXPECT_GT(small_after, 0);
  EXPECT_LE(small_after, 3 * 0.01 * (1 + 1e-12));
  EXPECT_GT(large_after, 1e4);
  // A ceiling holds the radius there.
  ReconstructionOptions capped;
  capped.max_outer_iterations = 3;
  capped.initial_trust_radius = capped.max_trust_radius = 1e4;
  double capped_after = 0;
  capped.inspect_solve = [&](const SolveInspection& inspection) {
    capped_after = inspection.trust_region_radius;
  };
  Reconstruct(sphere, {targets}, NoneFixed(sphere), capped);
  EXPECT_EQ(capped_after, 1e4);
  EXPECT_GT(small, 0);
  EXPECT_LT(small, 0.5 * large);
  ReconstructionOptions bad;
  for (double radius : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    bad.initial_trust_radius = radius;
    EXPECT_THROW(Reconstruct(sphere, {targets}, NoneFixed(sphere), bad),
                 InvalidInputError);
  }
  bad.initial_trust_radius = 10;
  bad.max_trust_radius = 1;
  EXPECT_THROW(Reconstruct(sphere, {targets}, NoneFixed(sphere), bad),
               InvalidInputError);
}

TEST(Reconstruct, TheFillOrderingChangesSpeedNotResult) {
  // The elephant with its feet fixed: the ordering groups cover free vertices
  // only, and both orders solve the same linear systems.
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  TargetField targets = MeshCurvatureTargets(elephant);
  ScaleCurvature(targets, 0.7);
  std::vector<bool> fixed(elephant.num_vertices());
  double low = 1e300;
  for (int v = 0; v < elephant.num_vertices(); ++v)
    low = std::min(low, elephant.vertex(v).y());
  for (int v = 0; v < elephant.num_vertices(); ++v)
    fixed[v] = elephant.vertex(v).y() < low + 0.03;
  ReconstructionOptions options;
  options.max_outer_iterations = 1;
  options.max_lm_iterations = 5;
  int inspected = 0;
  options.inspect_solve = [&](const SolveInspection& inspection) {
    ++inspected;
    EXPECT_EQ(inspection.elimination_positions.size(),
              inspection.free_blocks.size());
    EXPECT_GT(inspection.trust_region_radius, 0);
  };
  const ReconstructionResult nested =
      Reconstruct(elephant, {targets}, fixed, options);
  EXPECT_EQ(inspected, 1);
  options.ordering = FillOrdering::kSolverDefault;
  options.inspect_solve = nullptr;
  const ReconstructionResult other =
      Reconstruct(elephant, {targets}, fixed, options);
  EXPECT_EQ(nested.report.lm_iterations, other.report.lm_iterations);
  EXPECT_NEAR(nested.report.sigma, other.report.sigma, 1e-8);
  double worst = 0;
  for (std::size_t i = 0; i < elephant.positions.size(); ++i)
    worst = std::max(
        worst, std::abs(nested.mesh.positions[i] - other.mesh.positions[i]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(nested.report.sigma, 0.1);
  const int free =
      static_cast<int>(std::count(fixed.begin(), fixed.end(), false));
  EXPECT_EQ(nested.report.unknowns, 3 * free);
  EXPECT_GT(nested.report.jacobian_nonzeros, 0);
  ASSERT_EQ(nested.report.lm_iterations_per_outer_iteration.size(), 1u);
  EXPECT_EQ(nested.report.lm_iterations_per_outer_iteration[0],
            nested.report.lm_iterations);
}

TEST(Reconstruct, AStepLimitEndsEachSolveEarly) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  SetCurvature(targets, 0.5);
  ReconstructionOptions options;
  options.single_solve = false;  // a solve per outer iteration, converged
  options.max_lm_steps = 0;
  options.max_outer_iterations = 1;
  const ReconstructionResult converged =
      Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
  options.max_lm_steps = 1;
  int accepted = 0;
  options.progress = [&](const ProgressEvent& e) {
    if (!e.outer && e.lm_iteration > 0)
      ++accepted;  // rejected steps report too; none on this sphere
  };
  const ReconstructionResult limited =
      Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
  EXPECT_EQ(limited.report.lm_iterations, 1);
  EXPECT_EQ(accepted, 1);
  EXPECT_GT(converged.report.lm_iterations, 1);
  EXPECT_GT(limited.report.sigma, 0);
  EXPECT_LT(limited.report.sigma, converged.report.sigma);
  options.max_lm_steps = -1;
  EXPECT_THROW(Reconstruct(sphere, {targets}, NoneFixed(sphere), options),
               InvalidInputError);
}

TEST(Reconstruct, ALargeFoldFreeDeformationPassesTheFoldTest) {
  // κ1,2 → 1.5 / size on libcgal-demo's blob (Table 1's fourth row): the
  // blob rounds out, turning faces far from their input orientation without
  // folding any. A guard against the input's orientation stopped it; the
  // fold test against the neighbours lets it through.
  const Mesh blob = ReadMesh(testing::CgalMesh("blobby.off"));
  const MeshStatistics stats = ComputeMeshStatistics(blob);
  const double size =
      0.5 * (stats.bounding_box_max - stats.bounding_box_min).norm();
  TargetField targets = MeshCurvatureTargets(blob);
  SetCurvature(targets, 1.5 / size);
  std::vector<bool> fixed(blob.num_vertices(), false);
  fixed[0] = true;
  ReconstructionOptions options;
  options.single_solve = false;
  options.max_outer_iterations = 1;
  options.max_lm_steps = 0;  // one solve to convergence
  const ReconstructionResult result =
      Reconstruct(blob, {targets}, fixed, options);
  EXPECT_EQ(result.report.flipped_faces, 0);
  EXPECT_GT(result.report.sigma, 0.85);
  int turned = 0;  // faces whose normal turned past 90° from the input's
  for (const auto& f : blob.faces) {
    auto normal = [&f](const Mesh& m) {
      return Eigen::Vector3d((m.vertex(f[1]) - m.vertex(f[0]))
                                 .cross(m.vertex(f[2]) - m.vertex(f[0])));
    };
    turned += normal(blob).dot(normal(result.mesh)) < 0;
  }
  EXPECT_GT(turned, 0);
  EXPECT_EQ(result.report.sliver_faces, 0);
}

TEST(Reconstruct, TheReportCountsFactorizationsAndWhyStepsWereRejected) {
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  TargetField targets = MeshCurvatureTargets(elephant);
  NegateCurvature(targets, {Which::kK2});
  ReconstructionOptions options;
  options.single_solve = false;
  options.max_outer_iterations = 1;
  options.max_lm_steps = 0;  // one solve to convergence
  options.threads = 1;
  // The feet's targets negated too: the free vertices next to them are
  // pulled both ways, a run with rejected steps of both kinds. (The crease
  // barrier keeps every edge far from its fold limit, so that the guard
  // refuses nothing here: its wall refuses as a cost that cannot be
  // evaluated.)
  options.fixed_targets = FixedTargets::kEdited;
  options.crease_barrier = false;
  const ReconstructionReport r =
      Reconstruct(elephant, {targets}, FixedBelowY(elephant, -0.45), options)
          .report;
  EXPECT_GT(r.rejected_lm_steps,
            0);  // this edit has some of each kind but non-finite
  // The mesh-wide guard sees the trial points (Ceres copies them to the
  // positions before its evaluation callback) and refuses some.
  EXPECT_GT(r.rejected_by_guard, 0);
  EXPECT_GT(r.rejected_cost_increase, 0);
  EXPECT_EQ(
      r.rejected_by_guard + r.rejected_non_finite + r.rejected_cost_increase,
      r.rejected_lm_steps);
  EXPECT_EQ(r.factorizations, r.lm_iterations);
  // The input's smallest angle is 30°: the barrier keeps the result's
  // corners above 5°.
  EXPECT_EQ(r.sliver_faces, 0);
  EXPECT_GE(r.smallest_angle_degrees, 5);
  // Every term's energy, named as the term list names the terms that carry
  // energy; the start has only curvature energy, the solve trades some of
  // it for the others.
  std::vector<std::string> names;
  for (const auto& term : EnergyTermList())
    if (term->carries_energy()) names.push_back(term->name());
  ASSERT_EQ(r.energy_before.size(), names.size());
  ASSERT_EQ(r.energy_after.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(r.energy_before[i].first, names[i]);
    EXPECT_EQ(r.energy_after[i].first, names[i]);
  }
  EXPECT_EQ(r.energy_before[0].first, "curvature");
  EXPECT_EQ(r.energy_before[1].first, "metric");
  EXPECT_GT(r.energy_before[0].second, 0);
  EXPECT_EQ(r.energy_before[1].second, 0);  // the metric at its reference
  EXPECT_LT(r.energy_after[0].second, r.energy_before[0].second);
  EXPECT_GT(r.energy_after[1].second, 0);
  options.strategy = StepStrategy::kDogleg;
  const ReconstructionReport dogleg =
      Reconstruct(elephant, {targets}, FixedBelowY(elephant, -0.45), options)
          .report;
  EXPECT_LT(dogleg.factorizations,
            dogleg.lm_iterations);  // a rejected step re-uses its factorization
}

TEST(Reconstruct, TwoScalesAtOnce) {
  // Keep the fine curvature, lower the coarse one in a cap (Figure 6b's
  // kind of edit): σ is reported per scale, and the coarse scale moves.
  const Mesh sphere = Icosphere(3, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  const double rho = AverageOneRingRadius(sphere, topology);
  const TargetField fine = MeshCurvatureTargets(sphere);
  const std::vector<bool> cap = SelectBall(sphere, {0, 0, 1}, 0.6);
  TargetField coarse = TargetsFromField(
      ComputeCurvatureField(sphere, topology,
                            BuildRegions(sphere, topology, 3 * rho)),
      &cap);
  SetCurvature(coarse, 0.5);
  ReconstructionOptions options;
  options.max_outer_iterations = 2;
  const ReconstructionResult result =
      Reconstruct(sphere, {fine, coarse}, NoneFixed(sphere), options);
  ASSERT_EQ(result.report.sigma_per_scale.size(), 2u);
  EXPECT_GT(result.report.sigma_per_scale[1], 0.2);
  EXPECT_GT(result.report.sigma, 0);
}

TEST(Reconstruct, RefusesBadInput) {
  const Mesh sphere = Icosphere(1, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  EXPECT_THROW(Reconstruct(sphere, {targets}, std::vector<bool>(3, false)),
               InvalidInputError);
  EXPECT_THROW(Reconstruct(sphere, {}, NoneFixed(sphere)), InvalidInputError);
  TargetField bad = targets;
  bad.k1[4] = std::nan("");
  EXPECT_THROW(Reconstruct(sphere, {bad}, NoneFixed(sphere)),
               InvalidInputError);
  ReconstructionOptions negative;
  negative.metric_weight = -1;
  EXPECT_THROW(Reconstruct(sphere, {targets}, NoneFixed(sphere), negative),
               InvalidInputError);
}

TEST(Reconstruct, AnInterruptStopsAtTheBestShapeSoFar) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  SetCurvature(targets, 0.5);
  ReconstructionOptions options;
  int lm_events = 0;
  options.progress = [&](const ProgressEvent& e) { lm_events += !e.outer; };
  options.interrupted = [&] { return lm_events >= 3; };
  const ReconstructionResult stopped =
      Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
  EXPECT_TRUE(stopped.report.interrupted);
  // Events for iterations 0, 1, 2; each accepted step ends an outer
  // iteration.
  EXPECT_EQ(stopped.report.lm_iterations, 2);
  EXPECT_EQ(stopped.report.outer_iterations, 2);
  EXPECT_GT(stopped.report.sigma, 0.1);  // on its way, not there
  EXPECT_LT(stopped.report.sigma, 0.999);
  EXPECT_NE(stopped.mesh.positions, sphere.positions);
  // Asked before anything ran: the input itself, nothing solved.
  options.interrupted = [] { return true; };
  const ReconstructionResult at_once =
      Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
  EXPECT_TRUE(at_once.report.interrupted);
  EXPECT_EQ(at_once.report.lm_iterations, 0);
  EXPECT_EQ(at_once.mesh.positions, sphere.positions);
  EXPECT_EQ(at_once.report.sigma, 0);
  // Never asked: a full solve.
  options.interrupted = [] { return false; };
  EXPECT_FALSE(Reconstruct(sphere, {targets}, NoneFixed(sphere), options)
                   .report.interrupted);
}

TEST(Reconstruct, SolverFaultsAreErrorsNotResults) {
  // Faults a healthy solve does not reach, injected after the solve (the
  // inspection hook sees the positions before the solver checks them): each
  // must end in SolverError, never in a returned shape.
  const Mesh sphere = Icosphere(2, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  ScaleCurvature(targets, 0.8);
  const std::array<int, 3> face = sphere.faces[7];
  auto solve_with =
      [&](const std::function<void(std::vector<double*>&)>& corrupt)
      -> std::string {
    ReconstructionOptions options;
    // A solve per outer iteration: the result is what the solve left, as
    // the hook changed it (a single solve keeps each outer iteration's
    // shape as its reset saw it).
    options.single_solve = false;
    options.max_outer_iterations = 1;
    options.max_lm_iterations = 3;
    options.inspect_solve = [&](const SolveInspection& inspection) {
      std::vector<double*> blocks = inspection.free_blocks;
      corrupt(blocks);
    };
    try {
      Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
    } catch (const SolverError& e) {
      return e.what();
    }
    return "no error";
  };
  // A collapsed face: its three corners at one point.
  const std::string collapsed = solve_with([&](std::vector<double*>& x) {
    for (int c : {1, 2})
      for (int i = 0; i < 3; ++i) x[face[c]][i] = x[face[0]][i];
  });
  EXPECT_EQ(collapsed.rfind("the solve made the mesh degenerate: ", 0), 0u)
      << collapsed;
  // A NaN coordinate.
  const std::string nan =
      solve_with([&](std::vector<double*>& x) { x[5][1] = std::nan(""); });
  EXPECT_EQ(nan, "the solver produced non-finite positions");
  // A flipped face: two of its corners swapped.
  // A fold's curvature costs more σ than any solve gains (its σ is below
  // the input's), so the evolution keeps the input instead: no folded
  // shape is returned. The result check (CountBadFaces) stays behind that.
  const std::string flipped = solve_with([&](std::vector<double*>& x) {
    for (int i = 0; i < 3; ++i) std::swap(x[face[1]][i], x[face[2]][i]);
  });
  EXPECT_EQ(flipped, "no error");
}

TEST(Reconstruct, ReportsProgress) {
  const Mesh sphere = Icosphere(2, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  SetCurvature(targets, 0.8);
  for (const bool single : {true, false}) {
    SCOPED_TRACE(single ? "one solve" : "a solve per outer iteration");
    int lm = 0, outer = 0, starts = 0;
    ReconstructionOptions options;
    options.single_solve = single;
    options.progress = [&](const ProgressEvent& e) {
      (e.outer ? outer : lm)++;
      starts += !e.outer && e.lm_iteration == 0;
    };
    const ReconstructionResult result =
        Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
    // One event per LM iteration and one for each solve's start; an outer
    // iteration whose σ fell is not one of the result's.
    const int ended = static_cast<int>(
        result.report.lm_iterations_per_outer_iteration.size());
    EXPECT_EQ(lm, result.report.lm_iterations + starts);
    EXPECT_TRUE(ended == outer || ended == outer + 1)
        << ended << " ended, " << outer << " outer";
    EXPECT_EQ(outer, result.report.outer_iterations);
    EXPECT_EQ(starts, single ? 1 : ended);
  }
  ReconstructionOptions options;
  const ReconstructionResult result =
      Reconstruct(sphere, {targets}, NoneFixed(sphere), options);
  // Every rejected step has one reason.
  EXPECT_EQ(result.report.rejected_lm_steps,
            result.report.rejected_by_guard +
                result.report.rejected_non_finite +
                result.report.rejected_cost_increase);
  EXPECT_GT(result.report.linear_solver_seconds, 0);
  EXPECT_GT(result.report.peak_memory_mb, 0);
}

TEST(Reconstruct, OneSolveRunsTheSameEvolutionAsASolvePerOuterIteration) {
  // The single solve moves the reference where the outer loop would build
  // a new problem: the same outer iterations to within a step, about the
  // same σ, and Ceres' preprocessing once. Were
  // the energy not continuous across a reset, Ceres would judge the next
  // step against a stale cost and the two would part.
  EllipsoidTwiceK1 ellipsoid;
  ReconstructionOptions& options = ellipsoid.options;
  options.max_outer_iterations = 12;
  options.single_solve = false;
  const ReconstructionResult apart = ellipsoid.Solve();
  options.single_solve = true;
  int outer_events = 0;
  std::vector<int> lm_events;  // per outer iteration, as the events name it
  options.progress = [&](const ProgressEvent& e) {
    if (e.outer) {
      EXPECT_EQ(e.outer_iteration, outer_events);
      ++outer_events;
    } else if (e.lm_iteration > 0) {
      lm_events.resize(
          std::max<std::size_t>(lm_events.size(), e.outer_iteration + 1));
      ++lm_events[e.outer_iteration];
    }
  };
  const ReconstructionResult together = ellipsoid.Solve();
  EXPECT_GT(apart.report.outer_iterations, 3);
  EXPECT_NEAR(together.report.outer_iterations, apart.report.outer_iterations,
              1);
  EXPECT_EQ(outer_events, together.report.outer_iterations);
  EXPECT_EQ(together.report.lm_iterations_per_outer_iteration, lm_events);
  // Ceres scales the Jacobian's columns by their norms at a solve's first
  // iteration, so the steps of one solve are measured as at the start and
  // part slowly from those of new solves (measured: the same σ through two
  // outer iterations, 0.928 against 0.913 after twelve).
  EXPECT_NEAR(together.report.sigma, apart.report.sigma, 0.03);
  EXPECT_GE(together.report.sigma, apart.report.sigma - 5e-3);
  EXPECT_GT(together.report.sigma, 0.9);
  EXPECT_EQ(together.report.flipped_faces, 0);
  EXPECT_EQ(together.report.sliver_faces, 0);
  options.max_lm_steps = 0;  // a reset needs a step count
  EXPECT_THROW(ellipsoid.Solve(), InvalidInputError);
}

TEST(Reconstruct, ContinuationLightensTheMetricWhereTheEvolutionCrawls) {
  // An ellipsoid asked for twice its κ1 crawls once the metric term holds
  // each step near its reference (σ still rising after 60 outer
  // iterations): continuation lightens the metric weight there and the
  // evolution gets further in as many iterations (measured 0.995 against
  // 0.974), with no fold or sliver.
  EllipsoidTwiceK1 ellipsoid;
  ReconstructionOptions& options = ellipsoid.options;
  options.max_outer_iterations = 60;
  options.min_sigma_gain = 1e-4;
  const ReconstructionResult plain = ellipsoid.Solve();
  options.metric_continuation_floor = 0.03;
  const ReconstructionResult continued = ellipsoid.Solve();
  EXPECT_EQ(plain.report.metric_scale, 1);
  EXPECT_LT(continued.report.metric_scale, 1);
  EXPECT_GT(continued.report.sigma, plain.report.sigma + 0.01);
  EXPECT_EQ(continued.report.flipped_faces, 0);
  EXPECT_EQ(continued.report.sliver_faces, 0);
}

TEST(Reconstruct, TheShapeBoundEndsTheEvolutionBeforeItIsPassed) {
  // The ellipsoid asked for twice its κ1 deforms smoothly; with small
  // steps (a trust radius of 1) its stretch contrast and roughness against
  // the input grow a little with every outer iteration (1.0007 after one,
  // 1.025 after 19). A bound halfway there ends the evolution about
  // halfway: the result stays within it, and the report says why the loop
  // ended.
  EllipsoidTwiceK1 ellipsoid;
  ellipsoid.options.max_outer_iterations = 20;
  ellipsoid.options.min_sigma_gain = 1e-5;
  ellipsoid.options.initial_trust_radius = 1;
  ellipsoid.options.max_trust_radius = 1;
  const ReconstructionResult free = ellipsoid.Solve();
  const MeshTopology topology = BuildTopology(ellipsoid.mesh);
  const ShapeSanityMeter meter(ellipsoid.mesh, topology);
  const double worst = meter.Worst(free.mesh.positions.data());
  ASSERT_GT(worst, 1.02);
  EXPECT_FALSE(free.report.stopped_at_shape_bound);
  EXPECT_EQ(
      free.report.max_stretch_contrast,
      std::max(1.0, MeasureShapeSanity(ellipsoid.mesh, free.mesh, topology)
                        .max_stretch_contrast));

  ellipsoid.options.shape_bound = 1 + (worst - 1) / 2;
  const ReconstructionResult bounded = ellipsoid.Solve();
  EXPECT_TRUE(bounded.report.stopped_at_shape_bound);
  EXPECT_LE(meter.Worst(bounded.mesh.positions.data()),
            ellipsoid.options.shape_bound);
  EXPECT_LT(bounded.report.outer_iterations, free.report.outer_iterations);
  EXPECT_LT(bounded.report.sigma, free.report.sigma);
  EXPECT_GT(bounded.report.sigma, 0);
}

TEST(Reconstruct, TheCreaseBarrierKeepsARidgeFromFoldingIntoABlade) {
  // A flat sheet asked for κ1 = 40 (the edges' own length is 1/8: a bend of
  // several radians per edge) on the vertices of its middle line, its
  // border held: the fit folds that line into a blade. With the crease
  // barrier no edge bends past a new crease (50° here), and the ridge still
  // rises.
  const Mesh sheet = HeightField(GaussianBump(0, 1), 1, 16).mesh;
  TargetField targets = MeshCurvatureTargets(sheet);
  std::vector<bool> ridge(sheet.num_vertices(), false);
  for (int v = 0; v < sheet.num_vertices(); ++v)
    ridge[v] = std::abs(sheet.vertex(v).x()) < 1e-9;
  SetCurvature(targets, 40, {Which::kK1, &ridge});
  std::vector<bool> fixed(sheet.num_vertices(), false);
  const MeshTopology topology = BuildTopology(sheet);
  for (int v = 0; v < sheet.num_vertices(); ++v)
    fixed[v] = topology.boundary_vertex[v];
  ReconstructionOptions options;
  options.threads = 1;
  options.shape_bound = 0;
  options.crease_barrier = false;
  const ReconstructionResult free =
      Reconstruct(sheet, {targets}, fixed, options);
  options.crease_barrier = true;
  const ReconstructionResult barred =
      Reconstruct(sheet, {targets}, fixed, options);
  EXPECT_GT(free.report.new_creases, 0);
  EXPECT_EQ(barred.report.new_creases, 0);
  EXPECT_LE(barred.report.max_bend_growth_degrees, kCreaseDegrees);
  EXPECT_GT(barred.report.sigma, barred.report.initial_sigma);
}

TEST(Reconstruct, TheReportSaysWhyTheEvolutionEnded) {
  EllipsoidTwiceK1 ellipsoid;
  ellipsoid.options.max_outer_iterations = 3;
  EXPECT_EQ(ellipsoid.Solve().report.stop_reason,
            StopReason::kOuterIterationLimit);
  ellipsoid.options.max_outer_iterations = 60;
  ellipsoid.options.min_sigma_gain = 0.05;  // the second outer iteration
  const ReconstructionReport slow = ellipsoid.Solve().report;
  EXPECT_EQ(slow.stop_reason, StopReason::kSlowGains);
  EXPECT_LT(slow.outer_iterations, 60);
  EXPECT_TRUE(slow.shortfall.empty()) << slow.shortfall;
  int events = 0;
  ellipsoid.options.progress = [&](const ProgressEvent&) { ++events; };
  ellipsoid.options.interrupted = [&] { return events >= 2; };
  EXPECT_EQ(ellipsoid.Solve().report.stop_reason, StopReason::kInterrupted);
}

TEST(Reconstruct, AResultFarBelowItsBoundSaysWhy) {
  // One outer iteration of tiny steps leaves σ near 0: the report says so
  // and names the stopping rule; the full solve has nothing to say.
  EllipsoidTwiceK1 ellipsoid;
  ellipsoid.options.max_outer_iterations = 1;
  ellipsoid.options.initial_trust_radius = 1e-4;
  const ReconstructionReport short_of = ellipsoid.Solve().report;
  ASSERT_LT(short_of.sigma, 0.5);
  EXPECT_NE(short_of.shortfall.find("below half of its bound 1.000"),
            std::string::npos)
      << short_of.shortfall;
  EXPECT_NE(short_of.shortfall.find("max_outer_iterations"), std::string::npos)
      << short_of.shortfall;
  ellipsoid.options = EllipsoidTwiceK1::OneThread();
  const ReconstructionReport full = ellipsoid.Solve().report;
  EXPECT_GT(full.sigma, 0.5);
  EXPECT_TRUE(full.shortfall.empty()) << full.shortfall;
}

TEST(Reconstruct, TheResultIsTheBestOuterIterationAndAFallDoesNotEndIt) {
  // The cow's feature enhancement with a light metric term: its fifth
  // outer iteration lowers σ (measured). The evolution goes on past it,
  // and the result is the best shape of all, never a later, worse one.
  const Mesh cow = ReadMesh(testing::CgalMesh("cow.off"));
  TargetField targets = MeshCurvatureTargets(cow);
  EnhanceFeatures(targets, 0.5);
  ReconstructionOptions options;
  options.threads = 1;
  options.metric_weight = 100;
  options.max_metric_stiffening = 1;  // stiffening takes the fall away,
  options.crease_barrier = false;     // and so does the crease barrier
  const ReconstructionResult r =
      Reconstruct(cow, {targets}, NoneFixed(cow), options);
  const std::vector<double>& sigmas = r.report.sigma_per_outer_iteration;
  ASSERT_EQ(static_cast<int>(sigmas.size()), r.report.outer_iterations);
  EXPECT_EQ(r.report.sigma, *std::max_element(sigmas.begin(), sigmas.end()));
  int falls_before_the_end = 0;
  for (std::size_t i = 1; i + 2 < sigmas.size(); ++i)
    falls_before_the_end +=
        sigmas[i] < *std::max_element(sigmas.begin(), sigmas.begin() + i);
  EXPECT_GE(falls_before_the_end, 1);
  const ShapeEnergy energy(cow, {targets}, options);
  EXPECT_NEAR(energy.Evaluate(r.mesh.positions.data()).overall.sigma(),
              r.report.sigma, 1e-12);
}

}  // namespace
}  // namespace cdsp
