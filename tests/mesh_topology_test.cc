#include "cdsp/core/mesh_topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/mesh_statistics.h"

namespace cdsp {
namespace {

TEST(MeshTopology, HingesAreConsistentWithTheFaces) {
  const Mesh mesh = OpenCylinder(1, 2, 12, 4).mesh;
  const MeshTopology topology = BuildTopology(mesh);
  EXPECT_EQ(topology.num_edges(), ComputeMeshStatistics(mesh).edges);
  int boundary = 0;
  for (const TopologyEdge& edge : topology.edges) {
    // face0 runs from → to → opposite0; face1 runs to → from → opposite1.
    const auto& f0 = mesh.faces[edge.face0];
    const int c = std::find(f0.begin(), f0.end(), edge.from) - f0.begin();
    ASSERT_LT(c, 3);
    EXPECT_EQ(f0[(c + 1) % 3], edge.to);
    EXPECT_EQ(f0[(c + 2) % 3], edge.opposite0);
    if (edge.is_boundary()) {
      ++boundary;
      EXPECT_EQ(edge.opposite1, -1);
      EXPECT_TRUE(topology.boundary_vertex[edge.from]);
      continue;
    }
    const auto& f1 = mesh.faces[edge.face1];
    const int d = std::find(f1.begin(), f1.end(), edge.to) - f1.begin();
    ASSERT_LT(d, 3);
    EXPECT_EQ(f1[(d + 1) % 3], edge.from);
    EXPECT_EQ(f1[(d + 2) % 3], edge.opposite1);
  }
  EXPECT_EQ(boundary, 2 * 12);
  // Every vertex lists its faces and edges.
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    for (int k = topology.vertex_face_offsets[v];
         k < topology.vertex_face_offsets[v + 1]; ++k) {
      const auto& f = mesh.faces[topology.vertex_faces[k]];
      EXPECT_NE(std::find(f.begin(), f.end(), v), f.end());
    }
    EXPECT_EQ(
        topology.vertex_edge_offsets[v + 1] - topology.vertex_edge_offsets[v],
        topology.boundary_vertex[v] ? 4 : 6);
  }
}

TEST(MeshTopology, RefusesWhatItCannotRepresent) {
  Mesh mesh;
  mesh.positions.resize(15);
  mesh.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  EXPECT_THROW(BuildTopology(mesh), InvalidInputError);
  mesh.faces = {{0, 1, 2}, {1, 2, 3}};
  EXPECT_THROW(BuildTopology(mesh), InvalidInputError);
  mesh.faces = {{0, 1, 1}};
  EXPECT_THROW(BuildTopology(mesh), InvalidInputError);
  mesh.faces = {{0, 1, 9}};
  EXPECT_THROW(BuildTopology(mesh), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
