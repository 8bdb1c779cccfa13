// The residual library: analytic Jacobians against Ceres' GradientChecker,
// the special cases of the curvature derivative, values against the
// curvature module, and a small solve with analytic and numeric terms.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <random>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/residuals/angle_barrier_cost_function.h"
#include "cdsp/residuals/conformal_cost_function.h"
#include "cdsp/residuals/curvature_cost_function.h"
#include "cdsp/residuals/displacement_cost_function.h"
#include "cdsp/residuals/fold_guard.h"
#include "cdsp/residuals/hinge_barrier_cost_function.h"
#include "cdsp/residuals/isometric_cost_function.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

struct Scene {
  Mesh mesh;
  std::shared_ptr<const MeshTopology> topology;
  double one_ring = 0;
};

Scene MakeScene(Mesh mesh, double noise, unsigned seed) {
  Scene scene;
  scene.topology = std::make_shared<const MeshTopology>(BuildTopology(mesh));
  scene.one_ring = AverageOneRingRadius(mesh, *scene.topology);
  std::mt19937 random(seed);
  std::normal_distribution<double> jitter(0, noise * scene.one_ring);
  for (double& x : mesh.positions) x += jitter(random);
  scene.mesh = std::move(mesh);
  return scene;
}

// Smallest gap between the eigenvalues of K(v), relative to the largest.
double RelativeEigenvalueGap(const MeshTopology& topology,
                             const RegionSet& regions, int v,
                             const std::vector<double*>& blocks) {
  std::vector<const double*> pointers(blocks.begin(), blocks.end());
  CurvatureTensor tensor;
  if (EvaluateCurvatureTensor(topology, regions, v, pointers.data(), &tensor) !=
      TensorStatus::kOk)
    return 0;
  const Eigen::Vector3d l =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(tensor.matrix)
          .eigenvalues();
  return std::min(l[1] - l[0], l[2] - l[1]) / l.cwiseAbs().maxCoeff();
}

// Whether central differences of `cost` at steps h and h/10 agree to 1e-7
// of the largest entry: where they do not, κ bends too sharply over the
// step (a nearly degenerate triangle nearby, say) for any finite
// difference to judge a Jacobian to 1e-6.
bool FiniteDifferencesConverge(const ceres::CostFunction& cost,
                               std::vector<double*> blocks, double h) {
  const int m = cost.num_residuals();
  double largest = 0, disagreement = 0;
  for (double* block : blocks) {
    for (int c = 0; c < 3; ++c) {
      double derivative[2][2];
      for (int s = 0; s < 2; ++s) {
        const double step = s == 0 ? h : h / 10;
        const double saved = block[c];
        double plus[2], minus[2];
        block[c] = saved + step;
        cost.Evaluate(blocks.data(), plus, nullptr);
        block[c] = saved - step;
        cost.Evaluate(blocks.data(), minus, nullptr);
        block[c] = saved;
        for (int r = 0; r < m; ++r)
          derivative[s][r] = (plus[r] - minus[r]) / (2 * step);
      }
      for (int r = 0; r < m; ++r) {
        largest = std::max(largest, std::abs(derivative[1][r]));
        disagreement = std::max(disagreement,
                                std::abs(derivative[0][r] - derivative[1][r]));
      }
    }
  }
  return disagreement <= 1e-7 * largest;
}

// The Jacobian of `cost` against central differences at step h, relative
// to the largest entry.
double CentralDifferenceError(const ceres::CostFunction& cost,
                              std::vector<double*> blocks, double h) {
  const int m = cost.num_residuals();
  std::vector<std::vector<double>> storage(blocks.size(),
                                           std::vector<double>(3 * m));
  std::vector<double*> jacobians;
  for (auto& j : storage) jacobians.push_back(j.data());
  double residuals[3];
  EXPECT_TRUE(cost.Evaluate(blocks.data(), residuals, jacobians.data()));
  double largest = 0, error = 0;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const double saved = blocks[k][c];
      double plus[3], minus[3];
      blocks[k][c] = saved + h;
      cost.Evaluate(blocks.data(), plus, nullptr);
      blocks[k][c] = saved - h;
      cost.Evaluate(blocks.data(), minus, nullptr);
      blocks[k][c] = saved;
      for (int r = 0; r < m; ++r) {
        const double numeric = (plus[r] - minus[r]) / (2 * h);
        largest = std::max(largest, std::abs(numeric));
        error = std::max(error, std::abs(numeric - storage[k][3 * r + c]));
      }
    }
  }
  return error / largest;
}

// GradientChecker on the curvature term of random vertices with random
// targets and masks, at generic points: vertices whose eigenvalues are
// within 5% of each other (near-umbilics, near-cylindric points) are left
// to the tests of those cases below, and so are points where finite
// differences do not converge. Returns the worst error over `samples`
// checked vertices; at most a tenth (rounded up) of the candidates may be
// skipped.
//
// Ceres 2.1's Ridders extrapolation (GradientChecker's numeric reference)
// is itself off by up to 1.5e-5 at a few vertices of a 3.5k-vertex scanned
// bunny, where central differences at 1e-7 ρ̄ agree with the Jacobian to 1e-9.
// There the central differences are the reference, for at most a tenth
// (rounded up) of the samples.
double WorstCurvatureError(Scene& scene, double scale, int samples,
                           unsigned seed,
                           PrincipalRule rule = PrincipalRule::kTangentPlane) {
  auto regions = std::make_shared<const RegionSet>(
      BuildRegions(scene.mesh, *scene.topology, scale * scene.one_ring));
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> pick(0, scene.mesh.num_vertices() - 1);
  std::uniform_real_distribution<double> target(-2, 2);
  const std::uint8_t masks[] = {kTargetK1 | kTargetK2, kTargetK1, kTargetK2};
  double worst = 0;
  int checked = 0, rough = 0, second_reference = 0;
  for (int attempt = 0; checked < samples && attempt < 50 * samples;
       ++attempt) {
    const int v = pick(random);
    if (regions->num_dependencies(v) == 0) continue;
    const std::vector<double*> blocks =
        CurvatureParameterBlocks(*regions, v, scene.mesh.positions.data());
    if (RelativeEigenvalueGap(*scene.topology, *regions, v, blocks) < 0.05)
      continue;
    const CurvatureCostFunction cost(scene.topology, regions, v, target(random),
                                     target(random), masks[checked % 3], 0.7,
                                     rule);
    if (!FiniteDifferencesConverge(cost, blocks, 1e-5 * scene.one_ring)) {
      ++rough;
      continue;
    }
    double error = testing::JacobianError(cost, blocks);
    if (error > 1e-6) {
      ++second_reference;
      error = CentralDifferenceError(cost, blocks, 1e-7 * scene.one_ring);
    }
    worst = std::max(worst, error);
    ++checked;
  }
  EXPECT_EQ(checked, samples);
  EXPECT_LE(rough, (samples + 9) / 10);
  EXPECT_LE(second_reference, (samples + 9) / 10);
  return worst;
}

TEST(CurvatureCostFunction, GradientCheckOnProceduralMeshes) {
  std::vector<std::pair<const char*, Scene>> scenes;
  scenes.emplace_back("icosphere", MakeScene(Icosphere(3, 1).mesh, 0.2,
                                             1));  // umbilic unless perturbed
  scenes.emplace_back("torus", MakeScene(Torus(3, 1, 40, 16).mesh, 0.05, 2));
  scenes.emplace_back("cylinder",
                      MakeScene(OpenCylinder(1, 2, 24, 8).mesh, 0.05, 3));
  scenes.emplace_back(
      "height field",
      MakeScene(HeightField(GaussianBump(0.5, 0.5), 1.5, 20).mesh, 0.05, 4));
  for (auto& [name, scene] : scenes) {
    for (double scale : {0.0, 2.0, 4.0}) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(scale));
      EXPECT_LE(WorstCurvatureError(scene, scale, testing::SampleBudget(30), 5),
                1e-6);
      // The rules that drop an eigenvalue of K (Eq. 18) too.
      EXPECT_LE(WorstCurvatureError(scene, scale, testing::SampleBudget(10), 5,
                                    PrincipalRule::kNormalEigenvector),
                1e-6);
      EXPECT_LE(WorstCurvatureError(scene, scale, testing::SampleBudget(10), 5,
                                    PrincipalRule::kSmallestEigenvalue),
                1e-6);
    }
  }
}

TEST(CurvatureCostFunction, GradientCheckOnRealMeshes) {
  for (const char* name : {"cow.off", "fandisk.off"}) {
    Scene scene = MakeScene(ReadMesh(testing::CgalMesh(name)), 0.02, 6);
    for (double scale : {0.0, 2.0, 4.0}) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(scale));
      EXPECT_LE(WorstCurvatureError(scene, scale, testing::SampleBudget(20), 7),
                1e-6);
    }
  }
}

TEST(CurvatureCostFunction, ValueIsTheCurvatureModulesToTheBit) {
  Scene scene = MakeScene(ReadMesh(testing::CgalMesh("cow.off")), 0, 0);
  for (double scale : {0.0, 2.0}) {
    auto regions = std::make_shared<const RegionSet>(
        BuildRegions(scene.mesh, *scene.topology, scale * scene.one_ring));
    const CurvatureField field =
        ComputeCurvatureField(scene.mesh, *scene.topology, *regions);
    for (int v = 0; v < scene.mesh.num_vertices(); v += 13) {
      // Target 0, weight 1: the residuals are −κ1, −κ2 exactly.
      const CurvatureCostFunction cost(scene.topology, regions, v, 0, 0,
                                       kTargetK1 | kTargetK2, 1);
      const std::vector<double*> blocks =
          CurvatureParameterBlocks(*regions, v, scene.mesh.positions.data());
      double residuals[2], with_jacobian[2];
      ASSERT_TRUE(cost.Evaluate(blocks.data(), residuals, nullptr));
      std::vector<std::vector<double>> storage(blocks.size(),
                                               std::vector<double>(6));
      std::vector<double*> jacobians;
      for (auto& j : storage) jacobians.push_back(j.data());
      ASSERT_TRUE(
          cost.Evaluate(blocks.data(), with_jacobian, jacobians.data()));
      EXPECT_EQ(-residuals[0], field.k1[v]);
      EXPECT_EQ(-residuals[1], field.k2[v]);
      EXPECT_EQ(with_jacobian[0], residuals[0]);
      EXPECT_EQ(with_jacobian[1], residuals[1]);
    }
  }
}

TEST(CurvatureCostFunction, NullJacobiansAndDegenerateGeometry) {
  Scene scene = MakeScene(Icosphere(2, 1).mesh, 0.02, 8);
  auto regions = std::make_shared<const RegionSet>(
      BuildRegions(scene.mesh, *scene.topology, 0));
  const CurvatureCostFunction cost(scene.topology, regions, 0, 1, 1,
                                   kTargetK1 | kTargetK2, 1);
  std::vector<double*> blocks =
      CurvatureParameterBlocks(*regions, 0, scene.mesh.positions.data());
  // Only some blocks want a Jacobian.
  std::vector<std::vector<double>> storage(blocks.size(),
                                           std::vector<double>(6, -7));
  std::vector<double*> jacobians(blocks.size(), nullptr);
  jacobians[1] = storage[1].data();
  double residuals[2];
  ASSERT_TRUE(cost.Evaluate(blocks.data(), residuals, jacobians.data()));
  EXPECT_NE(storage[1][0], -7);
  EXPECT_EQ(storage[0][0], -7);
  // A face collapsed to a line: false, no NaN.
  const auto face =
      scene.mesh
          .faces[scene.topology
                     ->vertex_faces[scene.topology->vertex_face_offsets[0]]];
  scene.mesh.vertex(face[0]) = scene.mesh.vertex(face[1]);
  residuals[0] = residuals[1] = 5;
  EXPECT_FALSE(cost.Evaluate(blocks.data(), residuals, jacobians.data()));
}

// Row of ∂κ/∂x (one principal curvature) for every dependency, as one
// vector, from the analytic Jacobian.
Eigen::VectorXd AnalyticRow(const CurvatureCostFunction& cost,
                            std::vector<double*> blocks, int row) {
  const int n = static_cast<int>(blocks.size());
  std::vector<std::vector<double>> storage(
      n, std::vector<double>(3 * cost.num_residuals()));
  std::vector<double*> jacobians;
  for (auto& j : storage) jacobians.push_back(j.data());
  double residuals[2];
  EXPECT_TRUE(cost.Evaluate(blocks.data(), residuals, jacobians.data()));
  Eigen::VectorXd gradient(3 * n);
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c)
      gradient[3 * k + c] = -storage[k][3 * row + c];  // weight 1: −∂r = ∂κ
  return gradient;
}

// Central differences of f(K) over every dependency coordinate.
template <typename F>
Eigen::VectorXd NumericGradientOfTensor(const MeshTopology& topology,
                                        const RegionSet& regions, int v,
                                        std::vector<double>& positions,
                                        double h, F f) {
  const int n = regions.num_dependencies(v);
  std::vector<double*> blocks =
      CurvatureParameterBlocks(regions, v, positions.data());
  std::vector<const double*> pointers(blocks.begin(), blocks.end());
  Eigen::VectorXd gradient(3 * n);
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) {
      const double saved = blocks[k][c];
      CurvatureTensor plus, minus;
      blocks[k][c] = saved + h;
      EvaluateCurvatureTensor(topology, regions, v, pointers.data(), &plus);
      blocks[k][c] = saved - h;
      EvaluateCurvatureTensor(topology, regions, v, pointers.data(), &minus);
      blocks[k][c] = saved;
      gradient[3 * k + c] = (f(plus.matrix) - f(minus.matrix)) / (2 * h);
    }
  }
  return gradient;
}

TEST(CurvatureCostFunction,
     EigenvalueRulesTakeTheOtherCurvatureFromHAtCylindricPoints) {
  // By the rules that drop an eigenvalue of K, on an exact cylinder κ2's
  // eigenvalue and the normal's are both zero: κ2 is not differentiable there.
  // The derivative used is Eq. 19's: ∂κ2 = 2 ∂H − ∂κ1 = ∂(trace K − κ1), the
  // derivative of the sum of the two eigenvalues that meet, which is smooth. It
  // must match central differences of that sum, and κ1 (distinct) keeps Eq. 18.
  Mesh cylinder = OpenCylinder(1, 2, 24, 8).mesh;
  const auto topology =
      std::make_shared<const MeshTopology>(BuildTopology(cylinder));
  const auto regions =
      std::make_shared<const RegionSet>(BuildRegions(cylinder, *topology, 0));
  const int v = 4 * 24 + 5;  // a middle ring vertex
  const CurvatureCostFunction cost(topology, regions, v, 0, 0,
                                   kTargetK1 | kTargetK2, 1,
                                   PrincipalRule::kNormalEigenvector);
  const std::vector<double*> blocks =
      CurvatureParameterBlocks(*regions, v, cylinder.positions.data());
  const Eigen::VectorXd dk1 = AnalyticRow(cost, blocks, 0);
  const Eigen::VectorXd dk2 = AnalyticRow(cost, blocks, 1);
  const double h = 1e-6;
  auto largest_eigenvalue = [](const Eigen::Matrix3d& K) {
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(K).eigenvalues()[2];
  };
  auto pair_sum = [&](const Eigen::Matrix3d& K) {
    return K.trace() - largest_eigenvalue(K);
  };
  const Eigen::VectorXd numeric_k1 = NumericGradientOfTensor(
      *topology, *regions, v, cylinder.positions, h, largest_eigenvalue);
  const Eigen::VectorXd numeric_pair = NumericGradientOfTensor(
      *topology, *regions, v, cylinder.positions, h, pair_sum);
  EXPECT_LE((dk1 - numeric_k1).cwiseAbs().maxCoeff(),
            1e-6 * numeric_k1.cwiseAbs().maxCoeff());
  EXPECT_LE((dk2 - numeric_pair).cwiseAbs().maxCoeff(),
            1e-6 * numeric_pair.cwiseAbs().maxCoeff());
  EXPECT_GT(dk2.norm(), 0);
}

TEST(CurvatureCostFunction, EigenvalueRulesTakeBothCurvaturesFromHAtUmbilics) {
  // By the rules that drop an eigenvalue of K, at an umbilic κ1 = κ2 and
  // neither is differentiable. Both rows are ∂H with H = ½ trace K (Eq. 20):
  // the average of the derivatives of the two eigenvalues that meet, plus half
  // the normal eigenvalue's derivative. A vertex of an icosphere's valence-5
  // vertex is an exact umbilic by symmetry.
  Mesh sphere = Icosphere(2, 1).mesh;
  const auto topology =
      std::make_shared<const MeshTopology>(BuildTopology(sphere));
  const auto regions =
      std::make_shared<const RegionSet>(BuildRegions(sphere, *topology, 0));
  const int v = 0;  // an original icosahedron vertex: five-fold symmetric
  const CurvatureCostFunction cost(topology, regions, v, 0, 0,
                                   kTargetK1 | kTargetK2, 1,
                                   PrincipalRule::kNormalEigenvector);
  const std::vector<double*> blocks =
      CurvatureParameterBlocks(*regions, v, sphere.positions.data());
  const Eigen::VectorXd dk1 = AnalyticRow(cost, blocks, 0);
  const Eigen::VectorXd dk2 = AnalyticRow(cost, blocks, 1);
  EXPECT_EQ(dk1, dk2);
  const Eigen::VectorXd numeric_h = NumericGradientOfTensor(
      *topology, *regions, v, sphere.positions, 1e-6,
      [](const Eigen::Matrix3d& K) { return 0.5 * K.trace(); });
  EXPECT_LE((dk1 - numeric_h).cwiseAbs().maxCoeff(),
            1e-6 * numeric_h.cwiseAbs().maxCoeff());
  // The average of ∂κ1 and ∂κ2 (the two largest eigenvalues' sum is smooth
  // at the umbilic) differs from ∂H by half the normal eigenvalue's
  // derivative, which is small next to the curvature's.
  auto curvature_sum = [](const Eigen::Matrix3d& K) {
    const Eigen::Vector3d l =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(K).eigenvalues();
    return 0.5 * (l[1] + l[2]);
  };
  const Eigen::VectorXd average = NumericGradientOfTensor(
      *topology, *regions, v, sphere.positions, 1e-6, curvature_sum);
  EXPECT_LE((dk1 - average).norm(), 0.15 * average.norm());
}

TEST(CurvatureCostFunction,
     TangentPlaneRuleIsSmoothAtCylindricPointsAndAveragesAtUmbilics) {
  // The tangent-plane rule has no normal eigenvalue to meet: on an exact
  // cylinder κ2 = 0 is a simple eigenvalue of the restricted tensor and
  // Jacobian and central differences agree.
  Mesh cylinder = OpenCylinder(1, 2, 24, 8).mesh;
  auto topology = std::make_shared<const MeshTopology>(BuildTopology(cylinder));
  auto regions =
      std::make_shared<const RegionSet>(BuildRegions(cylinder, *topology, 0));
  const int middle = 4 * 24 + 5;
  const CurvatureCostFunction on_cylinder(topology, regions, middle, 0, 0,
                                          kTargetK1 | kTargetK2, 1);
  EXPECT_LE(
      CentralDifferenceError(
          on_cylinder,
          CurvatureParameterBlocks(*regions, middle, cylinder.positions.data()),
          1e-6),
      1e-6);
  // At an umbilic both rows are the derivative of (κ1 + κ2)/2 = ½ trace P K P,
  // which is smooth (the normal n turns with the faces).
  Mesh sphere = Icosphere(2, 1).mesh;
  topology = std::make_shared<const MeshTopology>(BuildTopology(sphere));
  regions =
      std::make_shared<const RegionSet>(BuildRegions(sphere, *topology, 0));
  const CurvatureCostFunction at_umbilic(topology, regions, 0, 0, 0,
                                         kTargetK1 | kTargetK2, 1);
  std::vector<double*> blocks =
      CurvatureParameterBlocks(*regions, 0, sphere.positions.data());
  const Eigen::VectorXd dk1 = AnalyticRow(at_umbilic, blocks, 0);
  EXPECT_EQ(dk1, AnalyticRow(at_umbilic, blocks, 1));
  Eigen::VectorXd numeric_mean(dk1.size());
  const double h = 1e-6;
  for (int j = 0; j < dk1.size(); ++j) {
    double& x = blocks[j / 3][j % 3];
    const double saved = x;
    double plus[2], minus[2];
    x = saved + h;
    ASSERT_TRUE(at_umbilic.Evaluate(blocks.data(), plus, nullptr));
    x = saved - h;
    ASSERT_TRUE(at_umbilic.Evaluate(blocks.data(), minus, nullptr));
    x = saved;
    numeric_mean[j] =
        -0.5 * ((plus[0] + plus[1]) - (minus[0] + minus[1])) / (2 * h);
  }
  EXPECT_LE((dk1 - numeric_mean).cwiseAbs().maxCoeff(),
            1e-6 * numeric_mean.cwiseAbs().maxCoeff());
  EXPECT_GT(dk1.norm(), 0);
}

TEST(MetricCostFunctions, GradientCheck) {
  std::mt19937 random(9);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    double a[3], b[3], c[3];
    for (double* p : {a, b, c})
      for (int k = 0; k < 3; ++k) p[k] = uniform(random);
    const ConformalCostFunction conformal({1.0, 0.9, 1.2}, 0.8);
    EXPECT_LE(testing::JacobianError(conformal, {a, b, c}), 1e-6) << trial;
    const IsometricCostFunction isometric(0.7, 1.3);
    EXPECT_LE(testing::JacobianError(isometric, {a, b}), 1e-6) << trial;
    const DisplacementCostFunction displacement({0.1, 0.2, 0.3}, 2.0);
    EXPECT_LE(testing::JacobianError(displacement, {a}), 1e-6) << trial;
  }
}

TEST(MetricCostFunctions, ValuesAndDegenerateInput) {
  double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const double* face[] = {a, b, c};
  double r[3];
  const double pi = kPi;
  ASSERT_TRUE(ConformalCostFunction({pi / 2, pi / 4, pi / 4}, 2)
                  .Evaluate(face, r, nullptr));
  EXPECT_NEAR(r[0], 0, 1e-15);
  EXPECT_NEAR(r[1], 0, 1e-15);
  ASSERT_TRUE(ConformalCostFunction({pi / 3, pi / 3, pi / 3}, 2)
                  .Evaluate(face, r, nullptr));
  EXPECT_NEAR(r[0], 2 * (pi / 3 - pi / 2), 1e-15);
  const double* edge[] = {a, b};
  ASSERT_TRUE(IsometricCostFunction(2, 3).Evaluate(edge, r, nullptr));
  EXPECT_DOUBLE_EQ(r[0], 3 * (1 - 0.5));
  const double* vertex[] = {b};
  ASSERT_TRUE(
      DisplacementCostFunction({0.5, 0, 0}, 2).Evaluate(vertex, r, nullptr));
  EXPECT_EQ(r[0], 1);
  // Jacobians for some blocks only.
  double j1[9] = {0}, j_edge[3] = {0};
  double* some[] = {nullptr, j1, nullptr};
  ASSERT_TRUE(ConformalCostFunction({1, 1, 1}, 1).Evaluate(face, r, some));
  EXPECT_NE(j1[0] * j1[0] + j1[1] * j1[1] + j1[4] * j1[4], 0);
  double* edge_jacobians[] = {nullptr, j_edge};
  ASSERT_TRUE(IsometricCostFunction(2, 3).Evaluate(edge, r, edge_jacobians));
  EXPECT_DOUBLE_EQ(j_edge[0], -3.0 / 2);
  double* none[] = {nullptr};
  EXPECT_TRUE(DisplacementCostFunction({0, 0, 0}, 1).Evaluate(vertex, r, none));
  // Collapsed input: false.
  const double* flat[] = {a, b, b};
  EXPECT_FALSE(ConformalCostFunction({1, 1, 1}, 1).Evaluate(flat, r, nullptr));
  const double* zero[] = {a, a};
  EXPECT_FALSE(IsometricCostFunction(1, 1).Evaluate(zero, r, nullptr));
}

TEST(FoldGuard, FailsWhenTheFaceTurnsOverNotAtACrease) {
  // A flat face (a, b, c) in z = 0 and the apexes of its three neighbours,
  // across (a, b), (b, c) and (c, a), also flat.
  double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  double ab[3] = {0.5, -1, 0}, bc[3] = {1, 1, 0}, ca[3] = {-1, 0.5, 0};
  const double* star[] = {a, b, c, ab, bc, ca};
  const double degrees = kPi / 180;
  auto refusals = std::make_shared<std::atomic<int>>(0);
  const FoldGuard guard(
      {3, 4, 5}, {150 * degrees, 150 * degrees, 150 * degrees}, 6, refusals);
  ASSERT_EQ(guard.parameter_block_sizes().size(), 6u);
  double r = 7, j[6][3];
  double* jacobians[] = {j[0], j[1], j[2], j[3], j[4], j[5]};
  EXPECT_TRUE(guard.Evaluate(star, &r, jacobians));
  EXPECT_EQ(r, 0);
  EXPECT_EQ(j[5][2], 0);
  // One neighbour folded up by 170°: a sharp crease, allowed.
  ab[1] = -std::cos(170 * degrees);
  ab[2] = std::sin(170 * degrees);
  EXPECT_TRUE(guard.Evaluate(star, &r, nullptr));
  // The face itself turned over (c moved across (a, b)): all three against.
  ab[1] = -1;
  ab[2] = 0;
  c[1] = -0.5;
  EXPECT_FALSE(guard.Evaluate(star, &r, nullptr));
  // Everything turned over together is no fold.
  c[1] = 1;
  for (double* p : {a, b, c, ab, bc, ca}) {  // a half turn about x
    p[1] = -p[1];
    p[2] = -p[2];
  }
  EXPECT_TRUE(guard.Evaluate(star, &r, nullptr));
  // A boundary face has fewer blocks; collapsed, it refuses.
  const FoldGuard boundary({3, -1, -1}, {150 * degrees, 0, 0}, 4, refusals);
  ASSERT_EQ(boundary.parameter_block_sizes().size(), 4u);
  double flat[3] = {2, 0, 0};
  const double* collapsed[] = {a, b, flat, ab};
  EXPECT_FALSE(boundary.Evaluate(collapsed, &r, nullptr));
  EXPECT_EQ(refusals->load(), 2);
}

TEST(AngleBarrier, GradientCheckBelowAndAboveTheFloor) {
  std::mt19937 random(4);
  std::uniform_real_distribution<double> uniform(-1, 1);
  const double floor = 30 * kPi / 180;  // random triangles often cross it
  const AngleBarrierCostFunction barrier({floor, floor, floor}, 0.7);
  int active = 0;
  for (int trial = 0; trial < 50; ++trial) {
    double a[3], b[3], c[3];
    for (double* p : {a, b, c})
      for (int k = 0; k < 3; ++k) p[k] = uniform(random);
    const double* face[] = {a, b, c};
    double r[3];
    ASSERT_TRUE(barrier.Evaluate(face, r, nullptr));
    active += r[0] > 0 || r[1] > 0 || r[2] > 0;
    EXPECT_LE(testing::JacobianError(barrier, {a, b, c}), 1e-6) << trial;
  }
  EXPECT_GT(active, 10);  // the check covered the barrier's rising part
}

// An edge from (0,0,0) to (1,0,0) with its two faces bent by `bend`
// radians: face 0 in the xy-plane, face 1 turned about the x-axis.
std::array<std::array<double, 3>, 4> BentHinge(double bend) {
  return {{{0, 0, 0},
           {1, 0, 0},
           {0.4, 1, 0},
           {0.6, -std::cos(bend), -std::sin(bend)}}};
}

TEST(HingeBarrier, ZeroBelowTheOnsetRisingWithoutBoundToTheLimit) {
  const double degrees = kPi / 180;
  const HingeBarrierCostFunction barrier(120 * degrees, 150 * degrees, 2);
  double r = -1;
  for (double bend : {0.0, 60.0, 119.0}) {
    auto hinge = BentHinge(bend * degrees);
    const double* blocks[] = {hinge[0].data(), hinge[1].data(), hinge[2].data(),
                              hinge[3].data()};
    ASSERT_TRUE(barrier.Evaluate(blocks, &r, nullptr)) << bend;
    EXPECT_EQ(r, 0) << bend;
  }
  double last = 0;
  for (double bend : {130.0, 140.0, 145.0, 149.0, 149.9}) {
    auto hinge = BentHinge(bend * degrees);
    const double* blocks[] = {hinge[0].data(), hinge[1].data(), hinge[2].data(),
                              hinge[3].data()};
    ASSERT_TRUE(barrier.Evaluate(blocks, &r, nullptr)) << bend;
    const double t = (std::cos(bend * degrees) - std::cos(150 * degrees)) /
                     (std::cos(120 * degrees) - std::cos(150 * degrees));
    EXPECT_NEAR(r, 2 * (1 - t) * (1 - t) / t, 1e-9 * (1 + r)) << bend;
    EXPECT_GT(r, last) << bend;
    last = r;
  }
  EXPECT_GT(last, 100);
  // At and past the limit the evaluation fails, like the fold guard's.
  auto hinge = BentHinge(155 * degrees);
  const double* past[] = {hinge[0].data(), hinge[1].data(), hinge[2].data(),
                          hinge[3].data()};
  EXPECT_FALSE(barrier.Evaluate(past, &r, nullptr));
}

TEST(HingeBarrier, GradientCheckAgainstNumericDifferences) {
  std::mt19937 random(9);
  std::uniform_real_distribution<double> bend(100, 149), jitter(-0.2, 0.2);
  const double degrees = kPi / 180;
  const HingeBarrierCostFunction barrier(110 * degrees, 150 * degrees, 0.7);
  const auto numeric =
      NumericHingeBarrierCostFunction(110 * degrees, 150 * degrees, 0.7);
  int active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    auto hinge = BentHinge(bend(random) * degrees);
    for (auto& p : hinge)
      for (double& x : p) x += jitter(random);
    std::vector<double*> blocks;
    for (auto& p : hinge) blocks.push_back(p.data());
    double r;
    if (!barrier.Evaluate(blocks.data(), &r, nullptr)) continue;
    active += r > 0;
    EXPECT_LE(testing::JacobianError(barrier, blocks), 1e-6) << trial;
    double numeric_r;
    ASSERT_TRUE(numeric->Evaluate(blocks.data(), &numeric_r, nullptr));
    EXPECT_EQ(numeric_r, r);
  }
  EXPECT_GT(active, 15);  // the check covered the barrier's rising part
}

TEST(AngleBarrier, ZeroAboveTheFloorRisingWithoutBoundBelow) {
  const double degrees = kPi / 180;
  const AngleBarrierCostFunction barrier(
      {10 * degrees, 10 * degrees, 10 * degrees}, 2);
  // A right isosceles triangle: 90°, 45°, 45°.
  double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const double* face[] = {a, b, c};
  double r[3];
  ASSERT_TRUE(barrier.Evaluate(face, r, nullptr));
  EXPECT_EQ(r[0] + r[1] + r[2], 0);
  // Corner b at 5°: t = sin 5° / sin 10°, r = w (1 − t)² / t.
  c[1] = std::tan(5 * degrees);
  ASSERT_TRUE(barrier.Evaluate(face, r, nullptr));
  const double t = std::sin(5 * degrees) / std::sin(10 * degrees);
  EXPECT_NEAR(r[1], 2 * (1 - t) * (1 - t) / t, 1e-12);
  EXPECT_EQ(r[0], 0);  // 90°
  // Thinner and thinner: the cost grows past any bound; a cap (an angle
  // near 180°) costs as a sliver does.
  double previous = r[1];
  for (double angle : {1.0, 0.1, 0.01}) {
    c[1] = std::tan(angle * degrees);
    ASSERT_TRUE(barrier.Evaluate(face, r, nullptr));
    EXPECT_GT(r[1], 10 * previous);
    previous = r[1];
  }
  double cap_c[3] = {0.5, 0.01, 0};
  const double* cap[] = {a, b, cap_c};
  ASSERT_TRUE(barrier.Evaluate(cap, r, nullptr));
  EXPECT_GT(r[2], 1);     // 177.7°
  EXPECT_GT(r[0], r[2]);  // 1.15°
  // Collapsed: false.
  c[1] = 0;
  EXPECT_FALSE(barrier.Evaluate(face, r, nullptr));
  // With a wall at 5°: 6° costs, 4° is refused.
  const AngleBarrierCostFunction walled(
      {10 * degrees, 10 * degrees, 10 * degrees}, 2,
      {5 * degrees, 5 * degrees, 5 * degrees});
  c[1] = std::tan(6 * degrees);
  ASSERT_TRUE(walled.Evaluate(face, r, nullptr));
  EXPECT_GT(r[1], 0);
  c[1] = std::tan(4 * degrees);
  EXPECT_FALSE(walled.Evaluate(face, r, nullptr));
}

TEST(NumericTwins, ResidualsAreTheFormulasComputedIndependently) {
  // The twins differentiate the analytic terms' own Evaluate, so equal
  // values there prove nothing; the values are checked against the
  // formulas evaluated another way: corner angles one by one, and κ from
  // the curvature field of the whole mesh.
  double a[3] = {0.1, 0.2, 0}, b[3] = {1, 0.1, 0.2}, c[3] = {0.2, 1.1, -0.1};
  const double* face[] = {a, b, c};
  const Eigen::Vector3d p[3] = {Eigen::Vector3d(a), Eigen::Vector3d(b),
                                Eigen::Vector3d(c)};
  double analytic[3];
  ConformalCostFunction({1, 1, 1}, 0.5).Evaluate(face, analytic, nullptr);
  for (int k = 0; k < 3; ++k) {
    const double angle = CornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
    EXPECT_NEAR(analytic[k], 0.5 * (1 - angle), 1e-14) << k;  // w (α_ref − α')
  }
  AngleBarrierCostFunction({1, 1, 1}, 0.5).Evaluate(face, analytic, nullptr);
  for (int k = 0; k < 3; ++k) {
    const double t =
        std::sin(CornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3])) /
        std::sin(1.0);
    EXPECT_NEAR(analytic[k], t < 1 ? 0.5 * (1 - t) * (1 - t) / t : 0, 1e-14)
        << k;  // w ψ(t)
  }
  EXPECT_GT(analytic[0] + analytic[1] + analytic[2],
            0);  // 1 rad floors: active here
  Scene scene = MakeScene(Torus(3, 1, 20, 10).mesh, 0.05, 10);
  auto regions = std::make_shared<const RegionSet>(
      BuildRegions(scene.mesh, *scene.topology, 0));
  const CurvatureField field =
      ComputeCurvatureField(scene.mesh, *scene.topology, *regions);
  const std::vector<double*> blocks =
      CurvatureParameterBlocks(*regions, 7, scene.mesh.positions.data());
  CurvatureCostFunction(scene.topology, regions, 7, 1, 0, kTargetK1 | kTargetK2,
                        2)
      .Evaluate(blocks.data(), analytic, nullptr);
  const double scale = std::abs(field.k1[7]) + std::abs(field.k2[7]);
  EXPECT_NEAR(analytic[0], 2 * (1 - field.k1[7]),
              1e-12 * scale);  // w (κ̂1 − κ'1)
  EXPECT_NEAR(analytic[1], 2 * (0 - field.k2[7]), 1e-12 * scale);
}

// A small reconstruction: pull a torus patch toward κ × 0.8 with conformal
// and displacement terms, once with analytic and once with numeric
// Jacobians.
ceres::Solver::Summary SolveSmallProblem(bool analytic,
                                         std::vector<double>* positions) {
  const Mesh torus = Torus(3, 1, 24, 12).mesh;
  *positions = torus.positions;
  const auto topology =
      std::make_shared<const MeshTopology>(BuildTopology(torus));
  const auto regions =
      std::make_shared<const RegionSet>(BuildRegions(torus, *topology, 0));
  const CurvatureField field =
      ComputeCurvatureField(torus, *topology, *regions);
  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  for (int v = 0; v < torus.num_vertices(); ++v) {
    const double w = std::sqrt(field.area[v]);
    std::vector<double*> blocks =
        CurvatureParameterBlocks(*regions, v, positions->data());
    const double t1 = 0.8 * field.k1[v], t2 = 0.8 * field.k2[v];
    ceres::CostFunction* cost =
        analytic ? static_cast<ceres::CostFunction*>(new CurvatureCostFunction(
                       topology, regions, v, t1, t2, kTargetK1 | kTargetK2, w))
                 : NumericCurvatureCostFunction(topology, regions, v, t1, t2,
                                                kTargetK1 | kTargetK2, w)
                       .release();
    problem.AddResidualBlock(cost, nullptr, blocks);
    const std::array<double, 3> reference = {torus.positions[3 * v],
                                             torus.positions[3 * v + 1],
                                             torus.positions[3 * v + 2]};
    problem.AddResidualBlock(
        analytic ? static_cast<ceres::CostFunction*>(
                       new DisplacementCostFunction(reference, 0.05))
                 : NumericDisplacementCostFunction(reference, 0.05).release(),
        nullptr, positions->data() + 3 * v);
  }
  for (const auto& f : torus.faces) {
    std::array<double, 3> angles;
    for (int j = 0; j < 3; ++j)
      angles[j] = CornerAngle(torus.vertex(f[j]), torus.vertex(f[(j + 1) % 3]),
                              torus.vertex(f[(j + 2) % 3]));
    const double w = std::sqrt(TriangleArea(
        torus.vertex(f[0]), torus.vertex(f[1]), torus.vertex(f[2])));
    problem.AddResidualBlock(
        analytic ? static_cast<ceres::CostFunction*>(
                       new ConformalCostFunction(angles, w))
                 : NumericConformalCostFunction(angles, w).release(),
        nullptr, positions->data() + 3 * f[0], positions->data() + 3 * f[1],
        positions->data() + 3 * f[2]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 10;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

TEST(ResidualLibrary, AnalyticAndNumericSolvesReachTheSameMinimum) {
  std::vector<double> analytic_positions, numeric_positions;
  const ceres::Solver::Summary analytic =
      SolveSmallProblem(true, &analytic_positions);
  const ceres::Solver::Summary numeric =
      SolveSmallProblem(false, &numeric_positions);
  ASSERT_TRUE(analytic.IsSolutionUsable());
  ASSERT_TRUE(numeric.IsSolutionUsable());
  EXPECT_LT(analytic.final_cost, 0.5 * analytic.initial_cost);
  // Same minimum: costs within 1e-6 relative, positions within 1e-5 of the
  // torus' size (central differences carry ~1e-8 relative Jacobian error).
  EXPECT_NEAR(analytic.final_cost, numeric.final_cost,
              1e-6 * numeric.final_cost);
  double difference = 0;
  for (std::size_t i = 0; i < analytic_positions.size(); ++i)
    difference = std::max(
        difference, std::abs(analytic_positions[i] - numeric_positions[i]));
  EXPECT_LT(difference, 1e-5 * 4);
  EXPECT_LE(analytic.iterations.size(), numeric.iterations.size());
}

}  // namespace
}  // namespace cdsp
