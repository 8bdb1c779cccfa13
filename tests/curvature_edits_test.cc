#include "cdsp/curvature/curvature_edits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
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

TEST(CurvatureEdits, BilateralFilterFollowsEquation15) {
  // A strip of vertices 0..5 on a line, all neighbours of each other.
  Mesh mesh;
  for (int i = 0; i < 6; ++i)
    mesh.positions.insert(mesh.positions.end(), {double(i), 0, 0});
  RegionSet all;
  all.member_offsets = {0};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) all.members.push_back(j);
    all.member_offsets.push_back(all.members.size());
  }
  all.edge_offsets.assign(7, 0);  // only the members matter here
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
