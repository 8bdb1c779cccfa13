#include "cdsp/core/edge_incidence.h"

#include <gtest/gtest.h>

#include "cdsp/core/procedural_shapes.h"

namespace cdsp {
namespace {

TEST(EdgeIncidence, TwoTriangles) {
  Mesh mesh;
  mesh.positions.resize(12);
  mesh.faces = {{0, 1, 2}, {2, 1, 3}};
  const EdgeIncidence incidence = BuildEdgeIncidence(mesh);
  ASSERT_EQ(incidence.num_edges(), 5);
  EXPECT_EQ(incidence.edges, (std::vector<std::array<int, 2>>{
                                 {0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}}));
  // The shared edge 1-2: face 0 runs 1→2 (corner 1), face 1 runs 2→1 (corner
  // 0).
  ASSERT_EQ(incidence.num_uses(2), 2);
  EXPECT_EQ(incidence.use(2, 0).face, 0);
  EXPECT_EQ(incidence.use(2, 0).corner, 1);
  EXPECT_TRUE(incidence.use(2, 0).forward);
  EXPECT_EQ(incidence.use(2, 1).face, 1);
  EXPECT_EQ(incidence.use(2, 1).corner, 0);
  EXPECT_FALSE(incidence.use(2, 1).forward);
  EXPECT_EQ(incidence.num_uses(0), 1);
}

TEST(EdgeIncidence, ClosedMeshHasTwoOpposedUsesPerEdge) {
  const Mesh mesh = Icosphere(3, 1).mesh;
  const EdgeIncidence incidence = BuildEdgeIncidence(mesh);
  EXPECT_EQ(incidence.num_edges(), 3 * mesh.num_faces() / 2);
  for (int e = 0; e < incidence.num_edges(); ++e) {
    ASSERT_EQ(incidence.num_uses(e), 2);
    EXPECT_NE(incidence.use(e, 0).forward, incidence.use(e, 1).forward);
    const auto [a, b] = incidence.edges[e];
    const EdgeUse& use = incidence.use(e, 0);
    const auto& face = mesh.faces[use.face];
    EXPECT_EQ(std::minmax(face[use.corner], face[(use.corner + 1) % 3]),
              std::minmax(a, b));
  }
}

TEST(EdgeIncidence, SkipsFacesThatUseAVertexTwice) {
  Mesh mesh;
  mesh.positions.resize(9);
  mesh.faces = {{0, 1, 1}, {0, 1, 2}};
  const EdgeIncidence incidence = BuildEdgeIncidence(mesh);
  EXPECT_EQ(incidence.num_edges(), 3);
  for (const EdgeUse& use : incidence.uses) EXPECT_EQ(use.face, 1);
}

}  // namespace
}  // namespace cdsp
