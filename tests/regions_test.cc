#include "cdsp/curvature/regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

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

// The members of v's region, sorted.
std::vector<int> MembersOf(const RegionSet& regions, int v) {
  return {regions.members.begin() + regions.member_offsets[v],
          regions.members.begin() + regions.member_offsets[v + 1]};
}

bool Contains(const std::vector<int>& sorted, int v) {
  return std::binary_search(sorted.begin(), sorted.end(), v);
}

TEST(Regions, GeodesicRegionsHoldTheVerticesWithinTheRadiusOnTheSphere) {
  // On the unit sphere the distance along the surface is the angle.
  const Mesh mesh = Icosphere(4, 1).mesh;
  const MeshTopology topology = BuildTopology(mesh);
  const double radius = 0.4;
  const RegionSet geodesic =
      BuildRegions(mesh, topology, radius, RegionReach::kGeodesic);
  const RegionSet euclidean = BuildRegions(mesh, topology, radius);
  EXPECT_EQ(geodesic.reach, RegionReach::kGeodesic);
  int near_the_rim = 0;
  for (int v = 0; v < mesh.num_vertices(); v += 13) {
    const std::vector<int> members = MembersOf(geodesic, v);
    const std::vector<int> in_space = MembersOf(euclidean, v);
    for (int w = 0; w < mesh.num_vertices(); ++w) {
      const double angle = std::acos(std::clamp(
          mesh.vertex(v).normalized().dot(mesh.vertex(w).normalized()), -1.0,
          1.0));
      SCOPED_TRACE(testing::Message() << v << " " << w << " at " << angle);
      // A path over the faces is no shorter than the chord, and within a
      // few percent of the arc.
      if (Contains(members, w)) {
        EXPECT_TRUE(Contains(in_space, w));
        EXPECT_LE(angle, radius * 1.01);
      } else if (angle <= 0.97 * radius) {
        ADD_FAILURE() << "a vertex well within the radius is missing";
      }
      // The chord is shorter than the arc: the vertices the arc leaves out.
      near_the_rim += Contains(in_space, w) && !Contains(members, w);
    }
  }
  EXPECT_GT(near_the_rim, 0);
}

TEST(Regions, GeodesicRegionsMatchTheEuclideanOnesOnAPlane) {
  // Fast marching is exact on a plane wherever the straight path crosses
  // the faces it unfolds; the edge paths it falls back on are longer.
  const Mesh plane = HeightField(GaussianBump(0, 1), 10, 20).mesh;
  const MeshTopology topology = BuildTopology(plane);
  const double radius = 4.5;
  const RegionSet geodesic =
      BuildRegions(plane, topology, radius, RegionReach::kGeodesic);
  const RegionSet euclidean = BuildRegions(plane, topology, radius);
  std::size_t geodesic_members = 0;
  for (int v = 0; v < plane.num_vertices(); ++v) {
    const std::vector<int> members = MembersOf(geodesic, v);
    const std::vector<int> in_space = MembersOf(euclidean, v);
    geodesic_members += members.size();
    for (int w : members) EXPECT_TRUE(Contains(in_space, w));
    for (int w : in_space) {
      if ((plane.vertex(w) - plane.vertex(v)).norm() <= 0.98 * radius) {
        EXPECT_TRUE(Contains(members, w)) << v << " " << w;
      }
    }
  }
  EXPECT_GT(geodesic_members,
            static_cast<std::size_t>(0.98 * euclidean.members.size()));
}

TEST(Regions, GeodesicRegionsStayOnTheirSideOfAThinTube) {
  // A torus whose tube (radius 0.3) is thinner than the regions (0.7): in
  // space, the region of a vertex on the outer equator reaches across the
  // tube to the inner side; along the surface that side is π · 0.3 ≈ 0.94
  // away.
  const int around = 96, tube = 24;
  const Mesh torus = Torus(3, 0.3, around, tube).mesh;
  const MeshTopology topology = BuildTopology(torus);
  const RegionSet geodesic =
      BuildRegions(torus, topology, 0.7, RegionReach::kGeodesic);
  const RegionSet euclidean = BuildRegions(torus, topology, 0.7);
  const Eigen::Vector3d outer(3.3, 0, 0), inner(2.7, 0, 0);
  int v = -1, opposite = -1;
  for (int w = 0; w < torus.num_vertices(); ++w) {
    if ((torus.vertex(w) - outer).norm() < 1e-9) v = w;
    if ((torus.vertex(w) - inner).norm() < 1e-9) opposite = w;
  }
  ASSERT_GE(v, 0);
  ASSERT_GE(opposite, 0);
  EXPECT_TRUE(Contains(MembersOf(euclidean, v), opposite));
  const std::vector<int> members = MembersOf(geodesic, v);
  EXPECT_FALSE(Contains(members, opposite));
  for (int w : members) {
    // The minor angle of w (around the tube), from the outer equator.
    const Eigen::Vector3d p = torus.vertex(w);
    const double minor = std::atan2(p.z(), std::hypot(p.x(), p.y()) - 3.0);
    EXPECT_LE(0.3 * std::abs(minor), 0.7 * 1.01) << w;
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
