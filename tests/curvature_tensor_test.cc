// The curvature tensor: values and directions on shapes with exact
// curvatures, signs, degenerate input, and the analytic derivative against
// central differences.
#include "cdsp/curvature/curvature_tensor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <sstream>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/io/mesh_io.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

struct Analysis {
  MeshTopology topology;
  RegionSet regions;
  CurvatureField field;
};

Analysis Analyze(const Mesh& mesh, double scale) {
  Analysis a{BuildTopology(mesh), {}, {}};
  a.regions = BuildRegions(mesh, a.topology,
                           scale * AverageOneRingRadius(mesh, a.topology));
  a.field = ComputeCurvatureField(mesh, a.topology, a.regions);
  return a;
}

std::vector<const double*> PositionsOf(const RegionSet& regions, int v,
                                       const std::vector<double>& positions) {
  std::vector<const double*> pointers;
  for (int k = 0; k < regions.num_dependencies(v); ++k)
    pointers.push_back(&positions[3 * regions.dependencies_of(v)[k]]);
  return pointers;
}

TEST(CurvatureTensor, SphereIsUmbilicConvexAndFlipsWithOrientation) {
  const ShapeWithCurvature sphere = Icosphere(5, 2);
  const Analysis a = Analyze(sphere.mesh, 2);
  Mesh inside_out = sphere.mesh;
  for (auto& f : inside_out.faces) std::swap(f[1], f[2]);
  const Analysis b = Analyze(inside_out, 2);
  for (int v = 0; v < sphere.mesh.num_vertices(); ++v) {
    // At twice the one-ring radius on a level-5 icosphere the worst vertex
    // is 0.6% off (docs/curvature-accuracy.md); the bound leaves room for
    // nothing else.
    EXPECT_NEAR(a.field.k1[v], 0.5, 0.01) << v;
    EXPECT_NEAR(a.field.k2[v], 0.5, 0.01) << v;
    EXPECT_GT(a.field.normal[v].dot(sphere.mesh.vertex(v)), 0.999 * 2);
    // Seen from the other side the sphere is concave, and the normal flips.
    EXPECT_NEAR(b.field.k1[v], -a.field.k2[v], 1e-12);
    EXPECT_NEAR(b.field.k2[v], -a.field.k1[v], 1e-12);
    EXPECT_LT(b.field.normal[v].dot(sphere.mesh.vertex(v)), 0);
  }
}

TEST(CurvatureTensor, CylinderValuesAndDirections) {
  const int around = 60;
  const ShapeWithCurvature cylinder = OpenCylinder(0.5, 3, around, 30);
  const MeshTopology topology = BuildTopology(cylinder.mesh);
  for (double scale : {0.0, 2.0}) {
    const Analysis a = Analyze(cylinder.mesh, scale);
    int checked = 0;
    for (int v = 0; v < cylinder.mesh.num_vertices(); ++v) {
      const double z = cylinder.mesh.vertex(v).z();
      if (std::abs(z) > 1.2) continue;  // regions clipped by the open ends
      ++checked;
      // Each axial edge bends by 2π/N over a chord of 2r sin(π/N) per
      // face: κ1 = (1/r)(π/N)/sin(π/N), 4.6e-4 relative at N = 60.
      const double expected = 2 * (kPi / around) / std::sin(kPi / around);
      EXPECT_NEAR(a.field.k1[v], expected, 1e-9) << v;
      EXPECT_NEAR(a.field.k2[v], 0, 1e-12) << v;
      // κ1 is the curvature around the axis, κ2 the one along it: the
      // tensor's eigenvector of κ1's eigenvalue is the axis itself.
      EXPECT_GT(std::abs(a.field.d1[v].dot(cylinder.d1[v])), 1 - 1e-8) << v;
      EXPECT_GT(std::abs(a.field.d2[v].z()), 1 - 1e-8) << v;
      const Eigen::Vector3d radial(cylinder.mesh.vertex(v).x(),
                                   cylinder.mesh.vertex(v).y(), 0);
      EXPECT_GT(a.field.normal[v].dot(radial.normalized()), 1 - 1e-8) << v;
      EXPECT_NEAR(a.field.d1[v].cross(a.field.d2[v]).dot(a.field.normal[v]), 1,
                  1e-12);
    }
    EXPECT_GT(checked, 1000);
  }
}

TEST(CurvatureTensor, TorusIncludingItsSaddles) {
  const ShapeWithCurvature torus = Torus(3, 1, 240, 80);
  const Analysis a = Analyze(torus.mesh, 0);
  for (int v = 0; v < torus.mesh.num_vertices(); ++v) {
    // Second-order convergence on this regular grid: 2.2e-3 (κ1) and
    // 5.6e-3 (κ2) at 120 × 40 fall by 4 at twice the resolution.
    EXPECT_NEAR(a.field.k1[v], torus.k1[v], 1e-3) << v;
    EXPECT_NEAR(a.field.k2[v], torus.k2[v], 2e-3) << v;
    EXPECT_GT(std::abs(a.field.d1[v].dot(torus.d1[v])), 1 - 1e-5) << v;
  }
}

// Largest and RMS error of κ1 and κ2 over every vertex.
struct Error {
  double max = 0, rms = 0;
};
Error CurvatureError(const ShapeWithCurvature& shape, double scale) {
  const Analysis a = Analyze(shape.mesh, scale);
  Error e;
  for (int v = 0; v < shape.mesh.num_vertices(); ++v) {
    for (double d :
         {a.field.k1[v] - shape.k1[v], a.field.k2[v] - shape.k2[v]}) {
      e.max = std::max(e.max, std::abs(d));
      e.rms += d * d;
    }
  }
  e.rms = std::sqrt(e.rms / (2 * shape.mesh.num_vertices()));
  return e;
}

TEST(CurvatureTensor, TorusConvergesAtSecondOrder) {
  // Doubling the resolution divides the error by about 4 at every scale
  // measured in one-ring radii (ρ̄ halves with the edges). Measured ratios:
  // 0.25 at the smallest scale; 0.28–0.39 at 2 and 4 ρ̄, where the coarsest
  // mesh (regions spanning a third of the tube) is not yet asymptotic (the
  // largest, 0.39, is coarse to middle at 4 ρ̄, whose coarse error the
  // tangent-plane rule makes smaller than the other rules do: 0.267
  // against 0.300; docs/curvature-accuracy.md).
  for (double scale : {0.0, 2.0, 4.0}) {
    SCOPED_TRACE(scale);
    const double bound = scale == 0 ? 0.27 : 0.41;
    const Error coarse = CurvatureError(Torus(3, 1, 60, 20), scale);
    const Error middle = CurvatureError(Torus(3, 1, 120, 40), scale);
    const Error fine = CurvatureError(Torus(3, 1, 240, 80), scale);
    EXPECT_LT(middle.max, bound * coarse.max);
    EXPECT_LT(fine.max, bound * middle.max);
    EXPECT_LT(middle.rms, bound * coarse.rms);
    EXPECT_LT(fine.rms, bound * middle.rms);
  }
}

TEST(CurvatureTensor, IcosphereRmsErrorFallsWithResolution) {
  // The twelve valence-5 vertices keep a 14% error at the smallest scale
  // whatever the level; the RMS error halves per level (their share of
  // the vertices quarters).
  const Error levels[3] = {CurvatureError(Icosphere(3, 1), 0),
                           CurvatureError(Icosphere(4, 1), 0),
                           CurvatureError(Icosphere(5, 1), 0)};
  for (int l = 0; l < 3; ++l) EXPECT_NEAR(levels[l].max, 0.145, 0.005) << l;
  EXPECT_LT(levels[1].rms, 0.6 * levels[0].rms);
  EXPECT_LT(levels[2].rms, 0.6 * levels[1].rms);
  // Two one-ring radii smooth the irregular vertices away.
  EXPECT_LT(CurvatureError(Icosphere(5, 1), 2).max, 0.007);
}

TEST(CurvatureTensor, CylinderMatchesItsClosedFormAtEveryResolutionAndScale) {
  for (int around : {30, 60, 120}) {
    const ShapeWithCurvature cylinder =
        OpenCylinder(1, 4, around, around * 2 / 3);
    const double expected = (kPi / around) / std::sin(kPi / around);
    for (double scale : {0.0, 2.0, 4.0}) {
      const Analysis a = Analyze(cylinder.mesh, scale);
      for (int v = 0; v < cylinder.mesh.num_vertices(); ++v) {
        if (std::abs(cylinder.mesh.vertex(v).z()) > 1)
          continue;  // away from the ends
        EXPECT_NEAR(a.field.k1[v], expected, 1e-9)
            << around << " " << scale << " " << v;
        EXPECT_NEAR(a.field.k2[v], 0, 1e-12);
      }
    }
  }
}

TEST(CurvatureTensor, HeightFieldBump) {
  const ShapeWithCurvature bump = HeightField(GaussianBump(0.5, 0.5), 1.5, 90);
  const Analysis a = Analyze(bump.mesh, 0);
  for (int v = 0; v < bump.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = bump.mesh.vertex(v);
    if (std::abs(p.x()) > 1.3 || std::abs(p.y()) > 1.3) continue;
    // The diagonal split of each grid square biases the estimate by a few
    // percent of |κ| ≤ 2 at this resolution.
    EXPECT_NEAR(a.field.k1[v], bump.k1[v], 0.03) << v;
    EXPECT_NEAR(a.field.k2[v], bump.k2[v], 0.03) << v;
    if (bump.k1[v] - bump.k2[v] > 0.3) {
      EXPECT_GT(std::abs(a.field.d1[v].dot(bump.d1[v])), 0.99) << v;
    }
  }
}

TEST(DecomposeCurvatureTensor, TheSwapAndTheNormalChoice) {
  // Eigenvalues 0 (x), 1 (y), 2 (z): the normal is x, κ1 = 2, κ2 = 1, and
  // by the swap κ1's direction is the eigenvector of κ2's eigenvalue.
  const Eigen::Matrix3d tensor = Eigen::Vector3d(0, 1, 2).asDiagonal();
  const Eigen::Vector3d tilted(3, 0.1, 0);
  for (PrincipalRule rule : {PrincipalRule::kNormalEigenvector,
                             PrincipalRule::kSmallestEigenvalue}) {
    for (const Eigen::Vector3d& hint : {Eigen::Vector3d(0, 0, 0), tilted}) {
      const PrincipalCurvatures p =
          DecomposeCurvatureTensor(tensor, hint, rule);
      // With a hint, directions lie in the plane orthogonal to it, here
      // tilted by atan(0.1 / 3) from the eigenvectors: cos = 0.99944.
      const double tolerance = hint.isZero() ? 1e-12 : 1e-3;
      EXPECT_EQ(p.k1, 2);
      EXPECT_EQ(p.k2, 1);
      EXPECT_NEAR(std::abs(p.d1.y()), 1, tolerance);
      EXPECT_NEAR(std::abs(p.d2.z()), 1, tolerance);
      EXPECT_NEAR(std::abs(p.normal.x()), 1, tolerance);
      EXPECT_EQ(p.eigenvalues[p.normal_index], 0);
    }
  }
  // The tangent-plane rule reads κ from the plane orthogonal to the hint:
  // there the y axis tilts by t = atan(0.1 / 3) towards x, so κ2 is
  // cos² t · 1 + sin² t · 0, and κ1 stays 2.
  const PrincipalCurvatures p = DecomposeCurvatureTensor(tensor, tilted);
  const double t = std::atan(0.1 / 3);
  EXPECT_NEAR(p.k1, 2, 1e-12);
  EXPECT_NEAR(p.k2, std::cos(t) * std::cos(t), 1e-12);
  EXPECT_NEAR(std::abs(p.u1.z()), 1, 1e-12);
  EXPECT_NEAR(p.u2.dot(tilted), 0, 1e-12);
  EXPECT_EQ(p.u1, p.d2);  // the swap
  // A cylinder-like tensor, eigenvalues {0, 0, 1}: only the surface normal
  // tells the normal (y) from the zero-curvature tangent (x). Every rule
  // that is given it agrees.
  const Eigen::Matrix3d cylinder = Eigen::Vector3d(0, 0, 1).asDiagonal();
  for (PrincipalRule rule :
       {PrincipalRule::kTangentPlane, PrincipalRule::kNormalEigenvector}) {
    const PrincipalCurvatures c =
        DecomposeCurvatureTensor(cylinder, Eigen::Vector3d(0, 2, 0), rule);
    EXPECT_EQ(c.k1, 1);
    EXPECT_EQ(c.k2, 0);
    EXPECT_NEAR(std::abs(c.d1.x()), 1, 1e-12);  // around the axis z
    EXPECT_NEAR(std::abs(c.d2.z()), 1, 1e-12);
    EXPECT_NEAR(std::abs(c.normal.y()), 1, 1e-12);
  }
}

TEST(DecomposeCurvatureTensor,
     TheTangentPlaneRuleIsContinuousWhereTheOthersJump) {
  // Two eigenvectors of K turn past each other in their angle to the
  // normal: the normal-eigenvector rule switches which eigenvalue it drops
  // and κ jumps; the tangent-plane rule moves by the small turn only.
  const Eigen::Matrix3d tensor = Eigen::Vector3d(1, 3, 5).asDiagonal();
  auto normal_at = [](double angle) {
    return Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
  };
  const double a = 0.25 * kPi - 1e-6,
               b = 0.25 * kPi + 1e-6;  // x and y equally near at 45°
  const PrincipalCurvatures jump_before = DecomposeCurvatureTensor(
      tensor, normal_at(a), PrincipalRule::kNormalEigenvector);
  const PrincipalCurvatures jump_after = DecomposeCurvatureTensor(
      tensor, normal_at(b), PrincipalRule::kNormalEigenvector);
  EXPECT_EQ(jump_before.k2, 3);  // dropped x
  EXPECT_EQ(jump_after.k2, 1);   // dropped y
  const PrincipalCurvatures before =
      DecomposeCurvatureTensor(tensor, normal_at(a));
  const PrincipalCurvatures after =
      DecomposeCurvatureTensor(tensor, normal_at(b));
  EXPECT_NEAR(before.k2, 2,
              1e-5);  // the tangent (−sin, cos, 0) at 45°: ½ (1 + 3)
  EXPECT_NEAR(after.k2 - before.k2, 0, 1e-5);
  EXPECT_EQ(before.k1, 5);
}

TEST(RegionFaceNormal, PointsAlongTheSurfaceNormal) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  const RegionSet regions = BuildRegions(sphere, topology, 0);
  for (int v = 0; v < sphere.num_vertices(); v += 11) {
    const auto positions = PositionsOf(regions, v, sphere.positions);
    const Eigen::Vector3d n =
        RegionFaceNormal(topology, regions, v, positions.data());
    EXPECT_GT(n.normalized().dot(sphere.vertex(v)), 0.999);
  }
}

TEST(CurvatureTensor, DegenerateGeometryIsReportedNotNaN) {
  ShapeWithCurvature shape = Icosphere(2, 1);
  Mesh& mesh = shape.mesh;
  const MeshTopology topology = BuildTopology(mesh);
  const RegionSet regions = BuildRegions(mesh, topology, 0);
  // Collapse face 0 onto a line: its vertices' regions are degenerate.
  const auto face = mesh.faces[0];
  mesh.vertex(face[2]) = 0.5 * (mesh.vertex(face[0]) + mesh.vertex(face[1]));
  CurvatureTensor tensor;
  std::vector<Eigen::Matrix3d> derivative;
  const auto positions = PositionsOf(regions, face[0], mesh.positions);
  EXPECT_EQ(EvaluateCurvatureTensor(topology, regions, face[0],
                                    positions.data(), &tensor),
            TensorStatus::kDegenerateFace);
  EXPECT_EQ(EvaluateCurvatureTensor(topology, regions, face[0],
                                    positions.data(), &tensor, &derivative),
            TensorStatus::kDegenerateFace);
  try {
    ComputeCurvatureField(mesh, topology, regions);
    ADD_FAILURE();
  } catch (const DegenerateGeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex"), std::string::npos);
  }
  // An unreferenced vertex has no region: zero, not NaN.
  Mesh extra = Icosphere(2, 1).mesh;
  extra.positions.insert(extra.positions.end(), {5, 5, 5});
  const MeshTopology extra_topology = BuildTopology(extra);
  const CurvatureField field = ComputeCurvatureField(
      extra, extra_topology, BuildRegions(extra, extra_topology, 0));
  EXPECT_EQ(field.k1.back(), 0);
  EXPECT_EQ(field.area.back(), 0);
}

// ---------------------------------------------------------------------------
// The derivative, against central differences.

double Perturbed(Mesh& mesh, double amount, unsigned seed) {
  const MeshTopology topology = BuildTopology(mesh);
  const double rho = AverageOneRingRadius(mesh, topology);
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, amount * rho);
  for (double& x : mesh.positions) x += noise(random);
  return rho;
}

// The contracted derivative equals uᵀ (∂K) u for random unit directions u.
void ExpectDirectionalDerivativeMatches(
    const MeshTopology& topology, const RegionSet& regions, int v,
    const double* const* positions, const CurvatureTensor& tensor,
    const std::vector<Eigen::Matrix3d>& derivative) {
  std::mt19937 random(v);
  std::normal_distribution<double> normal(0, 1);
  Eigen::Vector3d directions[3];
  for (auto& u : directions)
    u = Eigen::Vector3d(normal(random), normal(random), normal(random))
            .normalized();
  CurvatureTensor same;
  TensorDerivativeParts parts;
  ASSERT_EQ(
      EvaluateCurvatureTensor(topology, regions, v, positions, &same, &parts),
      TensorStatus::kOk);
  EXPECT_TRUE(same.matrix == tensor.matrix);
  std::vector<Eigen::Vector3d> gradient;
  DirectionalTensorDerivative(parts, same, directions, 3, &gradient);
  ASSERT_EQ(gradient.size(), 3u * regions.num_dependencies(v));
  double largest = 0, error = 0;
  for (int k = 0; k < regions.num_dependencies(v); ++k)
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) {
        const double full =
            directions[i].dot(derivative[3 * k + c] * directions[i]);
        largest = std::max(largest, std::abs(full));
        error = std::max(error, std::abs(full - gradient[3 * k + i][c]));
      }
  EXPECT_LE(error, 1e-10 * std::max(largest, 1.0));
}

// Largest entry-wise difference between the analytic and numeric
// derivatives of K over `vertices`, relative to the largest entry.
void ExpectDerivativeMatches(const Mesh& mesh, double radius, int samples,
                             const char* name) {
  SCOPED_TRACE(name);
  const MeshTopology topology = BuildTopology(mesh);
  const RegionSet regions = BuildRegions(mesh, topology, radius);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> pick(0, mesh.num_vertices() - 1);
  const double h = 1e-6 * AverageOneRingRadius(mesh, topology);
  double worst = 0;
  for (int sample = 0; sample < samples; ++sample) {
    const int v = pick(random);
    std::vector<double> positions = mesh.positions;
    const auto pointers = PositionsOf(regions, v, positions);
    CurvatureTensor tensor;
    std::vector<Eigen::Matrix3d> analytic;
    ASSERT_EQ(EvaluateCurvatureTensor(topology, regions, v, pointers.data(),
                                      &tensor, &analytic),
              TensorStatus::kOk);
    CurvatureTensor plain;
    ASSERT_EQ(
        EvaluateCurvatureTensor(topology, regions, v, pointers.data(), &plain),
        TensorStatus::kOk);
    // The same K to the bit, with or without the derivative.
    EXPECT_TRUE(plain.matrix == tensor.matrix);
    EXPECT_EQ(plain.area, tensor.area);
    ExpectDirectionalDerivativeMatches(topology, regions, v, pointers.data(),
                                       tensor, analytic);
    double largest = 0, error = 0;
    for (int k = 0; k < regions.num_dependencies(v); ++k) {
      for (int c = 0; c < 3; ++c) {
        double& x = positions[3 * regions.dependencies_of(v)[k] + c];
        const double saved = x;
        CurvatureTensor plus, minus;
        x = saved + h;
        EvaluateCurvatureTensor(topology, regions, v, pointers.data(), &plus);
        x = saved - h;
        EvaluateCurvatureTensor(topology, regions, v, pointers.data(), &minus);
        x = saved;
        const Eigen::Matrix3d numeric = (plus.matrix - minus.matrix) / (2 * h);
        largest = std::max(largest, numeric.cwiseAbs().maxCoeff());
        error = std::max(error,
                         (numeric - analytic[3 * k + c]).cwiseAbs().maxCoeff());
      }
    }
    ASSERT_GT(largest, 0);
    worst = std::max(worst, error / largest);
  }
  EXPECT_LE(worst, 1e-6);
  std::ostringstream text;
  text << std::scientific << worst;
  ::testing::Test::RecordProperty(std::string(name) + "_worst_relative_error",
                                  text.str());
}

TEST(CurvatureTensorDerivative, ProceduralShapes) {
  for (double scale : {0.0, 2.0, 4.0}) {
    Mesh sphere = Icosphere(3, 1).mesh;
    const double rho_s = Perturbed(sphere, 0.05, 1);
    ExpectDerivativeMatches(sphere, scale * rho_s, testing::SampleBudget(40),
                            "icosphere");
    Mesh torus = Torus(3, 1, 40, 16).mesh;
    const double rho_t = Perturbed(torus, 0.05, 2);
    ExpectDerivativeMatches(torus, scale * rho_t, testing::SampleBudget(40),
                            "torus");
    Mesh cylinder = OpenCylinder(1, 2, 24, 8).mesh;
    const double rho_c = Perturbed(cylinder, 0.05, 3);
    ExpectDerivativeMatches(cylinder, scale * rho_c, testing::SampleBudget(40),
                            "cylinder");
    Mesh bump = HeightField(GaussianBump(0.5, 0.5), 1.5, 24).mesh;
    const double rho_b = Perturbed(bump, 0.05, 4);
    ExpectDerivativeMatches(bump, scale * rho_b, testing::SampleBudget(40),
                            "height field");
  }
}

TEST(CurvatureTensorDerivative, RealMeshes) {
  for (const char* name : {"cow.off", "fandisk.off"}) {
    Mesh mesh = ReadMesh(testing::CgalMesh(name));
    const double rho = Perturbed(mesh, 0.02, 7);
    for (double scale : {0.0, 2.0, 4.0})
      ExpectDerivativeMatches(mesh, scale * rho, testing::SampleBudget(30),
                              name);
  }
}

}  // namespace
}  // namespace cdsp
