// Shape sanity: near 1 (contrast) and near 0 (roughness) for smooth
// deformations however large, high where one vertex is flung out.
#include "cdsp/core/shape_sanity.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"

namespace cdsp {
namespace {

TEST(ShapeSanity, AnUnchangedMeshIsPerfect) {
  const Mesh mesh = Icosphere(3, 1).mesh;
  const ShapeSanity s = MeasureShapeSanity(mesh, mesh, BuildTopology(mesh));
  EXPECT_DOUBLE_EQ(s.max_stretch_contrast, 1);
  EXPECT_EQ(s.max_roughness, 0);
  EXPECT_EQ(s.stretched_edges, 0);
  EXPECT_EQ(s.rough_vertices, 0);
  EXPECT_TRUE(s.flagged_vertices.empty());
  EXPECT_EQ(s.vertex_contrast.size(), mesh.positions.size() / 3);
  EXPECT_EQ(s.new_creases, 0);
  EXPECT_EQ(s.max_bend_growth_degrees, 0);
}

TEST(ShapeSanity, LargeSmoothDeformationsStayNearOne) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  // Rescaled by 5, turned by 70° and moved: contrast exactly 1.
  Mesh moved = sphere;
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 2, 3).normalized())
          .toRotationMatrix();
  for (int v = 0; v < moved.num_vertices(); ++v)
    moved.vertex(v) = 5 * turn * sphere.vertex(v) + Eigen::Vector3d(4, 0, 1);
  ShapeSanity s = MeasureShapeSanity(sphere, moved, topology);
  EXPECT_NEAR(s.max_stretch_contrast, 1, 1e-12);
  EXPECT_LT(s.max_roughness, 1e-9);  // affine: nothing left over
  EXPECT_TRUE(s.flagged_vertices.empty());
  // Blown up to an ellipsoid three times as long: stretched unevenly, but
  // smoothly (and affinely).
  const Mesh ellipsoid = Ellipsoid(3, 3, 1, 1).mesh;
  s = MeasureShapeSanity(sphere, ellipsoid, topology);
  EXPECT_GT(s.max_stretch_contrast, 1.05);
  EXPECT_LT(s.max_stretch_contrast, 2);
  EXPECT_LT(s.max_roughness, 1e-9);
  // Bent: z += x², a smooth deformation that is not affine.
  Mesh bent = sphere;
  for (int v = 0; v < bent.num_vertices(); ++v)
    bent.vertex(v).z() += bent.vertex(v).x() * bent.vertex(v).x();
  s = MeasureShapeSanity(sphere, bent, topology);
  EXPECT_GT(s.max_roughness, 1e-3);
  EXPECT_LT(s.max_roughness, 1);
  EXPECT_EQ(s.stretched_edges + s.rough_vertices, 0);
  EXPECT_EQ(s.new_creases, 0);
  EXPECT_LT(s.max_bend_growth_degrees, 25);  // well short of a crease
}

TEST(ShapeSanity, ShapeChangeLooksPastASimilarity) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 2, 3).normalized())
          .toRotationMatrix();
  // Rescaled by 2.5, turned and moved: no change of shape.
  Mesh moved = sphere;
  for (int v = 0; v < moved.num_vertices(); ++v)
    moved.vertex(v) = 2.5 * turn * sphere.vertex(v) + Eigen::Vector3d(4, 0, 1);
  ShapeChange change = MeasureShapeChange(sphere, moved.positions.data());
  EXPECT_NEAR(change.scale, 2.5, 1e-12);
  EXPECT_LT(change.max_relative, 1e-12);
  // The same with the north pole pulled out by 0.2 (at the input's size):
  // the largest change is that pole's, less the little the best fit shifts.
  int pole = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    if (sphere.vertex(v).z() > sphere.vertex(pole).z()) pole = v;
  moved.vertex(pole) += 2.5 * turn * Eigen::Vector3d(0, 0, 0.2);
  change = MeasureShapeChange(sphere, moved.positions.data());
  const double diagonal = UsedBoundingBox(sphere).diagonal().norm();
  EXPECT_NEAR(change.scale, 2.5, 0.01);
  EXPECT_NEAR(change.max_relative * diagonal, 0.2, 0.02);
  // A mirror image is no similarity: its change is large.
  Mesh mirrored = sphere;
  for (int v = 0; v < mirrored.num_vertices(); ++v)
    mirrored.vertex(v).x() =
        -mirrored.vertex(v).x() + 0.3 * mirrored.vertex(v).y();
  EXPECT_GT(MeasureShapeChange(sphere, mirrored.positions.data()).max_relative,
            0.05);
}

TEST(ShapeSanity, AFlungVertexIsFoundAndScoredByHowFarItFlew) {
  const Mesh sphere = Icosphere(4, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  const int v = 123;
  double length = 0;
  const int first = topology.vertex_edge_offsets[v];
  const int last = topology.vertex_edge_offsets[v + 1];
  for (int k = first; k < last; ++k) {
    const TopologyEdge& e = topology.edges[topology.vertex_edges[k]];
    length += (sphere.vertex(e.to) - sphere.vertex(e.from)).norm();
  }
  length /= last - first;
  Mesh spiked = sphere;
  spiked.vertex(v) *= 1 + 12 * length;  // 12 edge lengths out
  const ShapeSanity s = MeasureShapeSanity(sphere, spiked, topology);
  EXPECT_EQ(s.worst_vertex, v);
  EXPECT_GT(s.max_roughness, 11);
  EXPECT_LT(s.max_roughness, 12.5);
  const TopologyEdge& worst = topology.edges[s.worst_edge];
  EXPECT_TRUE(worst.from == v || worst.to == v);
  EXPECT_GT(s.max_stretch_contrast, kStretchContrastLimit);
  EXPECT_EQ(s.stretched_edges, last - first);  // its spokes, no others
  EXPECT_EQ(s.rough_vertices, 1);
  EXPECT_TRUE(std::binary_search(s.flagged_vertices.begin(),
                                 s.flagged_vertices.end(), v));
  // The spokes' other ends are flagged by their stretched edge; nothing else.
  EXPECT_EQ(static_cast<int>(s.flagged_vertices.size()), 1 + last - first);
}

TEST(ShapeSanity, ASliverThatOpensUpIsNotASpike) {
  // A flat grid whose input has vertex v pushed to 1 % of an edge from its
  // neighbour u; the result puts it back on the grid: its short edge grows
  // 100-fold, and the triangles get better.
  const Mesh grid = HeightField(GaussianBump(0, 1), 1, 10).mesh;
  const MeshTopology topology = BuildTopology(grid);
  const int v = 5 * 11 + 5, u = v + 1;  // (0, 0) and (0.2, 0)
  Mesh sliver = grid;
  sliver.vertex(v) = grid.vertex(u) + 0.01 * (grid.vertex(v) - grid.vertex(u));
  ShapeSanity s = MeasureShapeSanity(sliver, grid, topology);
  EXPECT_LT(s.max_stretch_contrast, kStretchContrastLimit);
  EXPECT_LT(s.max_roughness, kRoughnessLimit);
  EXPECT_TRUE(s.flagged_vertices.empty());
  // Flung up out of the plane by ten edge lengths instead, it is flagged.
  Mesh flung = sliver;
  flung.vertex(v).z() += 2;
  s = MeasureShapeSanity(sliver, flung, topology);
  EXPECT_GT(s.max_stretch_contrast, 3 * kStretchContrastLimit);
  EXPECT_GT(s.max_roughness, kRoughnessLimit);
  EXPECT_EQ(s.worst_vertex, v);
}

// A strip of two planes meeting along the x axis at a bend of `bend`
// degrees, four quads long.
Mesh BentStrip(double bend) {
  Mesh strip;
  const double t = bend * kPi / 180;
  for (int i = 0; i <= 4; ++i) {
    const double x = i;
    strip.positions.insert(strip.positions.end(),
                           {x, -std::cos(t), std::sin(t), x, 0, 0, x, 1, 0});
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) {
      const int a = 3 * i + j, b = a + 1, c = a + 3, d = a + 4;
      strip.faces.push_back({a, c, b});
      strip.faces.push_back({b, c, d});
    }
  return strip;
}

TEST(ShapeSanity, NewCreasesAreBendsGrownFarNotCreasesSharpened) {
  // The input's crease sharpened from 60° to 95°: grown by 35°, not new.
  const Mesh strip = BentStrip(60);
  const MeshTopology topology = BuildTopology(strip);
  ShapeSanity s = MeasureShapeSanity(strip, BentStrip(95), topology);
  EXPECT_EQ(s.new_creases, 0);
  EXPECT_NEAR(s.max_bend_growth_degrees, 35, 1e-9);
  // From 60° to 105°: grown by 45° to over 50°, a new crease on each of the
  // four edges along the axis.
  s = MeasureShapeSanity(strip, BentStrip(105), topology);
  EXPECT_EQ(s.new_creases, 4);
  EXPECT_NEAR(s.max_bend_growth_degrees, 45, 1e-9);
  EXPECT_NEAR(s.new_crease_share, 4.0 / 18, 1e-12);  // of 18 interior edges
  EXPECT_EQ(s.flagged_vertices, (std::vector<int>{1, 4, 7, 10, 13}));
  // A flat strip bent to 45°: grown past 40° but not to 50°.
  s = MeasureShapeSanity(BentStrip(0), BentStrip(45), BuildTopology(BentStrip(0)));
  EXPECT_EQ(s.new_creases, 0);
}

TEST(ShapeSanity, AShardIsANewCreaseWhereASmoothBumpIsNot) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  // One vertex pushed out by two edge lengths: its faces turn steeply.
  Mesh shard = sphere;
  shard.vertex(0) *= 1 + 2 * 0.19;
  ShapeSanity s = MeasureShapeSanity(sphere, shard, topology);
  EXPECT_GT(s.new_creases, 0);
  EXPECT_GT(s.max_bend_growth_degrees, 40);
  EXPECT_TRUE(std::binary_search(s.flagged_vertices.begin(),
                                 s.flagged_vertices.end(), 0));
  // A bump as high, spread over the sphere's radius: no crease.
  Mesh bump = sphere;
  for (int v = 0; v < bump.num_vertices(); ++v) {
    const double near = (sphere.vertex(v) - sphere.vertex(0)).squaredNorm();
    bump.vertex(v) *= 1 + 0.38 * std::exp(-near / 0.5);
  }
  s = MeasureShapeSanity(sphere, bump, topology);
  EXPECT_EQ(s.new_creases, 0);
}

}  // namespace
}  // namespace cdsp
