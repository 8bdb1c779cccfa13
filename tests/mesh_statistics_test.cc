#include "cdsp/io/mesh_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/openmesh/openmesh_conversion.h"

namespace cdsp {
namespace {

TEST(MeshStatistics, EquilateralTriangle) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 2, 0, 0, 1, std::sqrt(3.0), 0, 7, 7, 7};
  mesh.faces = {{0, 1, 2}};
  const MeshStatistics s = ComputeMeshStatistics(mesh);
  EXPECT_EQ(s.vertices, 4);
  EXPECT_EQ(s.unreferenced_vertices, 1);
  EXPECT_EQ(s.edges, 3);
  EXPECT_EQ(s.boundary_edges, 3);
  EXPECT_EQ(s.boundary_loops, 1);
  EXPECT_EQ(s.connected_components, 1);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.genus, 0);
  EXPECT_NEAR(s.edge_length_mean, 2, 1e-15);
  EXPECT_NEAR(s.total_area, std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(s.min_angle_degrees, 60, 1e-12);
  EXPECT_NEAR(s.aspect_ratio_max, 1, 1e-12);
  // The unreferenced vertex is not part of the bounding box.
  EXPECT_EQ(s.bounding_box_max, Eigen::Vector3d(2, std::sqrt(3.0), 0));
}

TEST(MeshStatistics, ComponentsAndGenus) {
  // A sphere and a torus side by side: two components, total genus 1.
  Mesh mesh = Icosphere(2, 1).mesh;
  const Mesh torus = Torus(3, 1, 20, 10).mesh;
  const int offset = mesh.num_vertices();
  for (int v = 0; v < torus.num_vertices(); ++v) {
    mesh.positions.insert(
        mesh.positions.end(),
        {torus.vertex(v).x() + 10, torus.vertex(v).y(), torus.vertex(v).z()});
  }
  for (const auto& f : torus.faces)
    mesh.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  const MeshStatistics s = ComputeMeshStatistics(mesh);
  EXPECT_EQ(s.connected_components, 2);
  EXPECT_EQ(s.euler_characteristic, 2);
  EXPECT_EQ(s.genus, 1);
  EXPECT_EQ(s.boundary_loops, 0);
}

}  // namespace
}  // namespace cdsp
