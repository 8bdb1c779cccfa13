#include "cdsp/curvature/regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/io/mesh_statistics.h"

namespace cdsp {
namespace {

TEST(Regions, SmallestScaleIsTheBarycentricCell) {
  const Mesh mesh = Torus(3, 1, 16, 8).mesh;
  const MeshTopology topology = BuildTopology(mesh);
  const RegionSet regions = BuildRegions(mesh, topology, 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    // Members: v alone. Faces: the incident ones, each a third. Edges: the
    // incident ones, each a half. Dependencies: the closed one-ring.
    EXPECT_EQ(regions.member_offsets[v + 1] - regions.member_offsets[v], 1);
    std::set<int> faces, edges, ring = {v};
    for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1];
         ++k) {
      EXPECT_EQ(regions.faces[k].hits(), 1);
      faces.insert(regions.faces[k].index());
    }
    for (int k = regions.edge_offsets[v]; k < regions.edge_offsets[v + 1];
         ++k) {
      EXPECT_EQ(regions.edges[k].hits(), 1);
      edges.insert(regions.edges[k].index());
    }
    std::set<int> incident_faces(
        topology.vertex_faces.begin() + topology.vertex_face_offsets[v],
        topology.vertex_faces.begin() + topology.vertex_face_offsets[v + 1]);
    std::set<int> incident_edges(
        topology.vertex_edges.begin() + topology.vertex_edge_offsets[v],
        topology.vertex_edges.begin() + topology.vertex_edge_offsets[v + 1]);
    for (int e : incident_edges) ring.insert(topology.Neighbor(e, v));
    EXPECT_EQ(faces, incident_faces);
    EXPECT_EQ(edges, incident_edges);
    EXPECT_EQ(
        std::set<int>(regions.dependencies_of(v),
                      regions.dependencies_of(v) + regions.num_dependencies(v)),
        ring);
  }
}

TEST(Regions, LargerScalesAreUnionsOfCellsWithinTheRadius) {
  const Mesh mesh = Icosphere(3, 1).mesh;
  const MeshTopology topology = BuildTopology(mesh);
  const double radius = 2.5 * AverageOneRingRadius(mesh, topology);
  const RegionSet regions = BuildRegions(mesh, topology, radius);
  for (int v = 0; v < mesh.num_vertices(); v += 7) {
    // On a convex sphere every vertex within the radius is reachable
    // through such vertices, so members = the vertices within the radius.
    std::vector<int> expected;
    for (int w = 0; w < mesh.num_vertices(); ++w)
      if ((mesh.vertex(w) - mesh.vertex(v)).norm() <= radius)
        expected.push_back(w);
    const std::vector<int> members(
        regions.members.begin() + regions.member_offsets[v],
        regions.members.begin() + regions.member_offsets[v + 1]);
    EXPECT_EQ(members, expected);
    EXPECT_GT(members.size(), 7u);
    // Fractions: the number of a face's (edge's) vertices that are members.
    for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1];
         ++k) {
      int hits = 0;
      for (int w : mesh.faces[regions.faces[k].index()])
        hits += std::binary_search(members.begin(), members.end(), w);
      EXPECT_EQ(regions.faces[k].hits(), hits);
    }
    for (int k = regions.edge_offsets[v]; k < regions.edge_offsets[v + 1];
         ++k) {
      const TopologyEdge& e = topology.edges[regions.edges[k].index()];
      EXPECT_EQ(
          regions.edges[k].hits(),
          int(std::binary_search(members.begin(), members.end(), e.from)) +
              int(std::binary_search(members.begin(), members.end(), e.to)));
    }
  }
}

TEST(Regions, RefuseARadiusThatIsNotAFiniteNumberAtLeastZero) {
  // NaN compared false everywhere and made every region its whole
  // component; a negative radius acted as a positive one.
  const Mesh sphere = Icosphere(2, 1).mesh;
  const MeshTopology topology = BuildTopology(sphere);
  for (double radius :
       {std::nan(""), -0.1, std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(radius);
    EXPECT_THROW(BuildRegions(sphere, topology, radius), InvalidInputError);
  }
  EXPECT_NO_THROW(BuildRegions(sphere, topology, 0));
  EXPECT_NO_THROW(BuildRegions(sphere, topology, 0.5));
}

TEST(Regions, AverageOneRingRadiusOfARegularGrid) {
  // A flat unit grid: interior vertices have 4 neighbours at 1 and 2 at √2.
  const ShapeWithCurvature plane = HeightField(GaussianBump(0, 1), 10, 20);
  const MeshTopology topology = BuildTopology(plane.mesh);
  const double rho = AverageOneRingRadius(plane.mesh, topology);
  EXPECT_GT(rho, 1.0);
  EXPECT_LT(rho, (4 + 2 * std::sqrt(2.0)) / 6 + 1e-12);
}

}  // namespace
}  // namespace cdsp
