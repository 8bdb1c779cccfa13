// The vertex selection every program fixes vertices with.
#include "cdsp/core/vertex_selection.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/core/statistics.h"

namespace cdsp {
namespace {

int Count(const std::vector<bool>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

TEST(VertexSelection, ThePartsAddUp) {
  const Mesh grid = HeightField(GaussianBump(0, 1), 1, 10).mesh;  // flat
  const MeshTopology topology = BuildTopology(grid);
  VertexSelection below;
  ParseBelow("x:-0.5", "test", below);
  EXPECT_EQ(below.below_axis, 0);
  EXPECT_EQ(below.below, -0.5);
  const std::vector<bool> left = SelectVertices(grid, topology, below);
  for (int v = 0; v < grid.num_vertices(); ++v)
    EXPECT_EQ(left[v], grid.vertex(v).x() < -0.5) << v;
  VertexSelection rim;
  rim.boundary = true;
  const std::vector<bool> boundary = SelectVertices(grid, topology, rim);
  EXPECT_EQ(Count(boundary), 4 * 10);
  rim.vertices = {0, grid.num_vertices() / 2};
  rim.below_axis = below.below_axis;
  rim.below = below.below;
  const std::vector<bool> all = SelectVertices(grid, topology, rim);
  for (int v = 0; v < grid.num_vertices(); ++v)
    EXPECT_EQ(all[v],
              left[v] || boundary[v] || v == 0 || v == grid.num_vertices() / 2)
        << v;
}

TEST(VertexSelection, TheLowestShareIsAtOrBelowItsPercentile) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  VertexSelection base;
  base.lowest_percent = 5;
  const std::vector<bool> fixed =
      SelectVertices(sphere, BuildTopology(sphere), base);
  std::vector<double> heights;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    heights.push_back(sphere.vertex(v).y());
  const double cut = Percentile(heights, 5);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    EXPECT_EQ(fixed[v], sphere.vertex(v).y() <= cut) << v;
  EXPECT_GE(Count(fixed), sphere.num_vertices() / 20);
  EXPECT_LT(Count(fixed), sphere.num_vertices() / 10);
}

TEST(VertexSelection, RefusesWhatNamesNothing) {
  const Mesh sphere = Icosphere(1, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  VertexSelection s;
  for (const char* bad : {"y", "w:1", "y:", "y:1x", "y:nan", ":1"})
    EXPECT_THROW(ParseBelow(bad, "--fix_below", s), InvalidInputError) << bad;
  try {
    ParseBelow("q:1", "--fix_below", s);
  } catch (const InvalidInputError& e) {
    EXPECT_STREQ(e.what(),
                 "--fix_below must be AXIS:VALUE with AXIS x, y or z, not "
                 "'q:1'");
  }
  s.vertices = {sphere.num_vertices()};
  EXPECT_THROW(SelectVertices(sphere, topology, s), InvalidInputError);
  s.vertices.clear();
  s.lowest_percent = 101;
  EXPECT_THROW(SelectVertices(sphere, topology, s), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
