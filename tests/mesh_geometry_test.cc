#include "cdsp/core/mesh_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cdsp/core/format.h"
#include "cdsp/core/procedural_shapes.h"

namespace cdsp {
namespace {

TEST(MeshGeometry, FaceAreaVectorAndArea) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 2, 0, 0, 0, 3, 0};
  mesh.faces = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_EQ(FaceAreaVector(mesh, 0), Eigen::Vector3d(0, 0, 6));
  EXPECT_EQ(FaceAreaVector(mesh, 1), Eigen::Vector3d(0, 0, -6));
  EXPECT_EQ(FaceArea(mesh, 0), 3);
  // The icosphere's faces add up to nearly the sphere's area.
  const Mesh sphere = Icosphere(3, 1).mesh;
  double area = 0;
  for (int f = 0; f < sphere.num_faces(); ++f) area += FaceArea(sphere, f);
  EXPECT_NEAR(area, 4 * kPi, 0.05 * 4 * kPi);
  EXPECT_LT(area, 4 * kPi);
}

TEST(MeshGeometry, BarycentricAreasShareEachFaceInThirds) {
  // The unit square as two triangles (0, 1, 2) and (0, 2, 3), each of area
  // ½: corners 0 and 2 are in both, 1 and 3 in one; vertex 4 in none.
  Mesh square;
  square.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 5, 5, 5};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<double> areas = BarycentricAreas(square);
  ASSERT_EQ(areas.size(), 5u);
  EXPECT_DOUBLE_EQ(areas[0], 1.0 / 3);
  EXPECT_DOUBLE_EQ(areas[1], 1.0 / 6);
  EXPECT_DOUBLE_EQ(areas[2], 1.0 / 3);
  EXPECT_DOUBLE_EQ(areas[3], 1.0 / 6);
  EXPECT_EQ(areas[4], 0);
}

TEST(MeshGeometry, ZeroAreaIsRelativeToTheFacesSize) {
  Mesh mesh;
  // Collinear up to rounding, at two very different sizes; and a needle
  // with an angle of 1e-6 rad, which is small but not zero.
  mesh.positions = {0, 0, 0, 1e-8, 0, 0, 2e-8, 1e-30, 0,
                    0, 0, 0, 1e8,  0, 0, 2e8,  1e-10, 0,
                    0, 0, 0, 1,    0, 0, 1,    1e-6,  0};
  mesh.faces = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  EXPECT_TRUE(IsZeroAreaFace(mesh, 0));
  EXPECT_TRUE(IsZeroAreaFace(mesh, 1));
  EXPECT_FALSE(IsZeroAreaFace(mesh, 2));
  mesh.positions[0] = std::nan("");
  EXPECT_TRUE(IsZeroAreaFace(mesh, 0));
}

TEST(MeshGeometry, AngleBetweenIsAccurateNearZeroAndPi) {
  const Eigen::Vector3d x(1, 0, 0);
  EXPECT_NEAR(AngleBetween(x, Eigen::Vector3d(1, 1e-9, 0)), 1e-9, 1e-20);
  EXPECT_NEAR(AngleBetween(x, Eigen::Vector3d(-1, 1e-9, 0)), kPi - 1e-9, 1e-15);
  EXPECT_DOUBLE_EQ(AngleBetween(x, Eigen::Vector3d(0, 0, 5)), kPi / 2);
  EXPECT_DOUBLE_EQ(90 / kDegreesPerRadian, kPi / 2);
}

TEST(MeshGeometry, TheBoundingBoxHoldsOnlyUsedVertices) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 2, 0, 100, 100, 100};
  EXPECT_TRUE(UsedBoundingBox(mesh).isEmpty());
  mesh.faces = {{0, 1, 2}};
  const Eigen::AlignedBox3d box = UsedBoundingBox(mesh);
  EXPECT_EQ(box.min(), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(box.max(), Eigen::Vector3d(1, 2, 0));
}

TEST(MeshGeometry, SmallestAngleIsTheThinnestCornerOfAnyFace) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, -0.01, 0};
  mesh.faces = {{0, 1, 2}};
  EXPECT_NEAR(SmallestAngleDegrees(mesh), 45, 1e-12);
  mesh.faces.push_back({0, 3, 1});  // a cap: atan(0.02) at 0 and at 1
  EXPECT_NEAR(SmallestAngleDegrees(mesh),
              std::atan(0.02) * kDegreesPerRadian, 1e-9);
  EXPECT_EQ(SmallestAngleDegrees(Mesh{}), 180);
}

TEST(MeshGeometry, MeanEdgeLengthIsOverTheFacesEdges) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  mesh.faces = {{0, 1, 2}};
  EXPECT_NEAR(MeanEdgeLength(mesh), (2 + std::sqrt(2.0)) / 3, 1e-15);
  EXPECT_EQ(MeanEdgeLength(Mesh{}), 0);
}

}  // namespace
}  // namespace cdsp
