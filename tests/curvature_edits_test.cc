#include "cdsp/curvature/curvature_edits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/curvature/score.h"

namespace cdsp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TargetField Field(std::vector<double> k1, std::vector<double> k2) {
  TargetField t;
  t.k1 = std::move(k1);
  t.k2 = std::move(k2);
  t.mask.assign(t.k1.size(), kTargetK1 | kTargetK2);
  return t;
}

TEST(CurvatureEdits, ScaleSetNegateOnEitherOrBothCurvatures) {
  TargetField t = Field({2, 1, 0.5}, {-1, 0, -0.5});
  ScaleCurvature(t, 2, {Which::kK1});
  EXPECT_EQ(t.k1, (std::vector<double>{4, 2, 1}));
  EXPECT_EQ(t.k2, (std::vector<double>{-1, 0, -0.5}));
  SetCurvature(t, 0, {Which::kK2});
  EXPECT_EQ(t.k2, (std::vector<double>{0, 0, 0}));
  const std::vector<bool> only_middle = {false, true, false};
  SetCurvature(t, 1.5, {Which::kBoth, &only_middle});
  EXPECT_EQ(t.k1, (std::vector<double>{4, 1.5, 1}));
  EXPECT_EQ(t.k2, (std::vector<double>{0, 1.5, 0}));
}

TEST(CurvatureEdits, NegatingKeepsThePairOrdered) {
  // κ2 → −κ2 at a saddle (3, −5): the pair becomes {3, 5}, so κ̂1 = 5.
  TargetField t = Field({3, 2}, {-5, 1});
  NegateCurvature(t, {Which::kK2});
  EXPECT_EQ(t.k1, (std::vector<double>{5, 2}));
  EXPECT_EQ(t.k2, (std::vector<double>{3, -1}));
}

TEST(CurvatureEdits, MapCurvatureChangesTheSelectedTargetsAndKeepsTheOrder) {
  // κ̂1 → κ̂1 − 3 on the first two vertices: (2, 1) crosses to (1, −1),
  // (4, 0) to (1, 0); the third stays.
  TargetField t = Field({2, 4, 5}, {1, 0, 1});
  const std::vector<bool> first_two = {true, true, false};
  MapCurvature(t, [](double k) { return k - 3; }, {Which::kK1, &first_two});
  EXPECT_EQ(t.k1, (std::vector<double>{1, 1, 5}));
  EXPECT_EQ(t.k2, (std::vector<double>{-1, 0, 1}));
}

TEST(CurvatureEdits, OnlySetTargetsChange) {
  TargetField t = Field({3, 3}, {1, 1});
  t.mask[1] = kTargetK2;
  ScaleCurvature(t, 10);
  EXPECT_EQ(t.k1, (std::vector<double>{30, 3}));
  EXPECT_EQ(t.k2,
            (std::vector<double>{10, 10}));  // vertex 1: only κ̂2 is a target
}

TEST(CurvatureEdits, ClampTwoAndOneSided) {
  TargetField t = Field({9, 2, -1}, {-9, -2, -8});
  ClampCurvature(t, -5, kInf);
  EXPECT_EQ(t.k1, (std::vector<double>{9, 2, -1}));
  EXPECT_EQ(t.k2, (std::vector<double>{-5, -2, -5}));
  ClampCurvature(t, -1.5, 1.5);
  EXPECT_EQ(t.k1, (std::vector<double>{1.5, 1.5, -1}));
  EXPECT_EQ(t.k2, (std::vector<double>{-1.5, -1.5, -1.5}));
  EXPECT_THROW(ClampCurvature(t, 2, 1), InvalidInputError);
}

TEST(CurvatureEdits, FeatureEnhancementGrowsTheDominantCurvature) {
  TargetField t = Field({3, 1, 2}, {-1, -3, 2});
  EnhanceFeatures(t, 0.5);
  // (3, −1): κ1 dominates, gains 0.5·(3 − 1). (1, −3): κ2 dominates and
  // moves away from zero. (2, 2): umbilic, no change.
  EXPECT_EQ(t.k1, (std::vector<double>{4, 1, 2}));
  EXPECT_EQ(t.k2, (std::vector<double>{-1, -4, 2}));
}

TEST(CurvatureEdits, CrossScaleTakesTheCoarseField) {
  const ShapeWithCurvature torus = Torus(3, 1, 30, 12);
  const MeshTopology topology = BuildTopology(torus.mesh);
  const double rho = AverageOneRingRadius(torus.mesh, topology);
  const CurvatureField fine = ComputeCurvatureField(
      torus.mesh, topology, BuildRegions(torus.mesh, topology, 0));
  const CurvatureField coarse = ComputeCurvatureField(
      torus.mesh, topology, BuildRegions(torus.mesh, topology, 4 * rho));
  TargetField t = TargetsFromField(fine);
  EXPECT_EQ(t.radius, 0);
  SetFromField(t, coarse);
  EXPECT_EQ(t.radius, 0);  // still targets for the smallest scale
  EXPECT_EQ(t.k1, coarse.k1);
  EXPECT_EQ(t.k2, coarse.k2);
  EXPECT_NE(t.k2, fine.k2);
}

// Vertices 0..n-1 on the x axis, one apart, all neighbours of each other.
struct LineOfVertices {
  explicit LineOfVertices(int n) {
    all.member_offsets = {0};
    for (int i = 0; i < n; ++i) {
      mesh.positions.insert(mesh.positions.end(), {double(i), 0, 0});
      for (int j = 0; j < n; ++j) all.members.push_back(j);
      all.member_offsets.push_back(all.members.size());
    }
    all.edge_offsets.assign(n + 1, 0);  // only the members matter here
  }
  Mesh mesh;
  RegionSet all;
};

// A field of n vertices whose directions are x, y and whose normal is z.
CurvatureField AlignedFrames(int n) {
  CurvatureField frames;
  frames.k1.assign(n, 0);
  frames.k2.assign(n, 0);
  frames.d1.assign(n, Eigen::Vector3d::UnitX());
  frames.d2.assign(n, Eigen::Vector3d::UnitY());
  frames.normal.assign(n, Eigen::Vector3d::UnitZ());
  frames.area.assign(n, 1);
  return frames;
}

TEST(CurvatureEdits, BilateralFilterFollowsEquation15) {
  LineOfVertices line(6);
  const Mesh& mesh = line.mesh;
  RegionSet& all = line.all;
  // A step: κ = 0 on the left half, 1 on the right.
  const TargetField step = Field({0, 0, 0, 1, 1, 1}, {0, 0, 0, 1, 1, 1});
  BilateralOptions options{1.0, 0.1, 1};
  TargetField t = step;
  BilateralFilter(t, mesh, all, options);
  // A narrow range kernel keeps the step (weights across it are e^-50).
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(t.k1[i], step.k1[i], 1e-15);
  // A wide range kernel is a spatial Gaussian average of the neighbours'
  // values κ_j (with κ_i in the numerator, as printed, nothing would move).
  options.range_sigma = 1e9;
  t = step;
  BilateralFilter(t, mesh, all, options);
  double weighted = 0, total = 0;
  for (int j = 0; j < 6; ++j) {
    const double w = std::exp(-(2.0 - j) * (2.0 - j) / 2);
    weighted += w * step.k1[j];
    total += w;
  }
  EXPECT_NEAR(t.k1[2], weighted / total, 1e-12);
  EXPECT_GT(t.k1[2], 0.1);
  // Zero widths are the defaults: σc half the neighbourhoods' radius, σs the
  // median |H| (0.5 here); neighbourhoods of radius 0 give no σc.
  EXPECT_THROW(BilateralFilter(t, mesh, all, {0, 1, 1}), InvalidInputError);
  all.radius = 2;
  TargetField defaults = step, explicit_widths = step;
  BilateralFilter(defaults, mesh, all);
  BilateralFilter(explicit_widths, mesh, all, {1.0, 0.5, 1});
  EXPECT_EQ(defaults.k1, explicit_widths.k1);
  EXPECT_NE(defaults.k1, step.k1);
  EXPECT_THROW(BilateralFilter(t, mesh, all, {-1, 1, 1}), InvalidInputError);
  EXPECT_THROW(BilateralFilter(t, mesh, all, {1, std::nan(""), 1}),
               InvalidInputError);
}

TEST(CurvatureEdits, TensorBilateralFilterAveragesTensors) {
  // Two vertices bent the same amount (κ 2, 0) in crossed directions: their
  // tensors average to an umbilic (1, 1), while their principal curvatures
  // alone would average to (2, 0) again.
  LineOfVertices line(2);
  CurvatureField frames = AlignedFrames(2);
  std::swap(frames.d1[1], frames.d2[1]);
  frames.normal[1] = -frames.normal[1];  // (d1, d2, normal) right-handed
  const TargetField crossed = Field({2, 2}, {0, 0});
  const BilateralOptions wide{1e9, 1e9, 1};
  TargetField t = crossed;
  TensorBilateralFilter(t, frames, line.mesh, line.all, wide);
  for (int v = 0; v < 2; ++v) {
    EXPECT_NEAR(t.k1[v], 1, 1e-12);
    EXPECT_NEAR(t.k2[v], 1, 1e-12);
  }
  t = crossed;
  BilateralFilter(t, line.mesh, line.all, wide);
  EXPECT_EQ(t.k1, crossed.k1);
  EXPECT_EQ(t.k2, crossed.k2);
  // `which` says which curvature takes the average.
  t = crossed;
  TensorBilateralFilter(t, frames, line.mesh, line.all, wide, {Which::kK2});
  EXPECT_EQ(t.k1, crossed.k1);
  EXPECT_NEAR(t.k2[0], 1, 1e-12);
  EXPECT_THROW(TensorBilateralFilter(t, AlignedFrames(3), line.mesh, line.all),
               InvalidInputError);
}

TEST(CurvatureEdits, TensorBilateralFilterWeighsBothCurvaturesAtOnce) {
  // With every frame alike the tensors' average is that of the curvatures,
  // under Eq. 15's range term for both: a umbilic step (κ1 = κ2 = 0 or 1)
  // is filtered as the scalar filter with the range width over √2 does.
  LineOfVertices line(6);
  const TargetField step = Field({0, 0, 0, 1, 1, 1}, {0, 0, 0, 1, 1, 1});
  TargetField tensor = step, scalar = step;
  TensorBilateralFilter(tensor, AlignedFrames(6), line.mesh, line.all,
                        {1.0, 0.8, 3});
  BilateralFilter(scalar, line.mesh, line.all, {1.0, 0.8 / std::sqrt(2.0), 3});
  for (int v = 0; v < 6; ++v) {
    EXPECT_NEAR(tensor.k1[v], scalar.k1[v], 1e-12) << v;
    EXPECT_NEAR(tensor.k2[v], scalar.k2[v], 1e-12) << v;
  }
  EXPECT_GT(tensor.k1[2], 0.05);  // the range kernel lets the step blur
}

// The mean of κ1 − κ2 over the targets.
double MeanGap(const TargetField& t) {
  double gap = 0;
  for (int v = 0; v < t.size(); ++v) gap += t.k1[v] - t.k2[v];
  return gap / t.size();
}

TEST(CurvatureEdits, TensorBilateralFilterRemovesTheBiasOfNoise) {
  // A unit sphere (κ1 = κ2 = 1) with noise along its normals: any
  // disturbance widens κ1 − κ2, and averaging κ1 and κ2 one by one keeps
  // that; the average of the tensors does not.
  ShapeWithCurvature sphere = Icosphere(4, 1);
  const MeshTopology topology = BuildTopology(sphere.mesh);
  const double one_ring = AverageOneRingRadius(sphere.mesh, topology);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int v = 0; v < sphere.mesh.num_vertices(); ++v) {
    const double r = 1 + 0.15 * one_ring * uniform(random);
    for (int c = 0; c < 3; ++c) sphere.mesh.positions[3 * v + c] *= r;
  }
  const CurvatureField noisy = ComputeCurvatureField(
      sphere.mesh, topology, BuildRegions(sphere.mesh, topology, 0));
  const RegionSet neighbourhoods =
      BuildRegions(sphere.mesh, topology, 4 * one_ring);
  const BilateralOptions smooth{2 * one_ring, 1e9, 10};
  TargetField scalar = TargetsFromField(noisy), tensor = scalar;
  BilateralFilter(scalar, sphere.mesh, neighbourhoods, smooth);
  TensorBilateralFilter(tensor, noisy, sphere.mesh, neighbourhoods, smooth);
  EXPECT_GT(MeanGap(TargetsFromField(noisy)), 1);  // the noise's bias
  EXPECT_GT(MeanGap(scalar), 0.5 * MeanGap(TargetsFromField(noisy)));
  EXPECT_LT(MeanGap(tensor), 0.05 * MeanGap(scalar));
  double scalar_error = 0, tensor_error = 0;
  for (int v = 0; v < tensor.size(); ++v) {
    scalar_error +=
        std::pow(scalar.k1[v] - 1, 2) + std::pow(scalar.k2[v] - 1, 2);
    tensor_error +=
        std::pow(tensor.k1[v] - 1, 2) + std::pow(tensor.k2[v] - 1, 2);
  }
  EXPECT_LT(tensor_error, 0.05 * scalar_error);
}

TEST(CurvatureEdits, LaplacianAveragesTheOneRing) {
  const ShapeWithCurvature shape = OpenCylinder(1, 1, 8, 2);
  const MeshTopology topology = BuildTopology(shape.mesh);
  TargetField t = Field(std::vector<double>(shape.mesh.num_vertices(), 0),
                        std::vector<double>(shape.mesh.num_vertices(), -1));
  const int v = 8;  // a middle-ring vertex, valence 6
  t.k1[v] = 6;
  LaplacianSmoothing(t, topology, 1, {Which::kK1});
  EXPECT_EQ(t.k1[v], 0);  // its neighbours were all 0
  for (int e = topology.vertex_edge_offsets[v];
       e < topology.vertex_edge_offsets[v + 1]; ++e) {
    const int w = topology.Neighbor(topology.vertex_edges[e], v);
    const int valence =
        topology.vertex_edge_offsets[w + 1] - topology.vertex_edge_offsets[w];
    EXPECT_DOUBLE_EQ(t.k1[w], 6.0 / valence);
  }
  EXPECT_EQ(t.k2, std::vector<double>(shape.mesh.num_vertices(), -1));
}

TEST(CurvatureEdits, Selections) {
  const Mesh mesh = Icosphere(2, 1).mesh;
  const std::vector<bool> cap = SelectBall(mesh, {0, 0, 1}, 0.5);
  int count = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_EQ(cap[v], mesh.vertex(v).z() > 0.87);
    count += cap[v];
  }
  EXPECT_GT(count, 0);
  EXPECT_EQ(SelectVertices(4, {1, 3}),
            (std::vector<bool>{false, true, false, true}));
  EXPECT_THROW(SelectVertices(4, {4}), InvalidInputError);
  TargetField t = Field({1, 1}, {0, 0});
  const std::vector<bool> wrong(3, true);
  EXPECT_THROW(ScaleCurvature(t, 2, {Which::kBoth, &wrong}), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
