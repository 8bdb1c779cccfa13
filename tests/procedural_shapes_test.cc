// The procedural shapes: valid meshes, on their surfaces, outward, with
// exact curvatures that match independent formulas.
#include "cdsp/core/procedural_shapes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/io/mesh_statistics.h"
#include "cdsp/io/mesh_validation.h"

namespace cdsp {
namespace {

// Six times the signed volume enclosed (positive for outward normals).
double SignedVolume(const Mesh& mesh) {
  double volume = 0;
  for (const auto& f : mesh.faces)
    volume += mesh.vertex(f[0]).dot(mesh.vertex(f[1]).cross(mesh.vertex(f[2])));
  return volume / 6;
}

void ExpectUnitOrthogonalTangents(const ShapeWithCurvature& shape, int v,
                                  const Eigen::Vector3d& normal) {
  EXPECT_NEAR(shape.d1[v].norm(), 1, 1e-12);
  EXPECT_NEAR(shape.d2[v].norm(), 1, 1e-12);
  EXPECT_NEAR(shape.d1[v].dot(shape.d2[v]), 0, 1e-12);
  EXPECT_NEAR(shape.d1[v].dot(normal), 0, 1e-12);
  EXPECT_NEAR(shape.d2[v].dot(normal), 0, 1e-12);
}

TEST(Icosphere, CountsRadiusAndCurvature) {
  for (int level = 0; level <= 4; ++level) {
    const ShapeWithCurvature shape = Icosphere(level, 2.5);
    const int expected = 10 * (1 << (2 * level)) + 2;
    ASSERT_EQ(shape.mesh.num_vertices(), expected);
    EXPECT_EQ(shape.mesh.num_faces(), 2 * expected - 4);
    EXPECT_TRUE(ValidateMesh(shape.mesh).ok());
    EXPECT_EQ(ComputeMeshStatistics(shape.mesh).genus, 0);
    EXPECT_GT(SignedVolume(shape.mesh), 0);
    for (int v = 0; v < shape.mesh.num_vertices(); ++v) {
      EXPECT_NEAR(shape.mesh.vertex(v).norm(), 2.5, 1e-12);
      EXPECT_EQ(shape.k1[v], 0.4);
      EXPECT_EQ(shape.k2[v], 0.4);
    }
  }
  // Inscribed in the ball, and within 0.1% of its volume at level 5.
  const double volume = SignedVolume(Icosphere(5, 1).mesh);
  EXPECT_LT(volume, 4 * kPi / 3);
  EXPECT_GT(volume, 0.999 * 4 * kPi / 3);
}

TEST(Ellipsoid, CurvaturesMatchTheClosedForms) {
  const double a = 1, b = 0.7, c = 0.4;
  const ShapeWithCurvature e = Ellipsoid(2, a, b, c);
  ASSERT_EQ(e.mesh.num_vertices(), 162);
  const double abc2 = a * a * b * b * c * c;
  for (int v = 0; v < e.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = e.mesh.vertex(v);
    EXPECT_NEAR(p.cwiseQuotient(Eigen::Vector3d(a, b, c)).norm(), 1, 1e-12);
    const double h =
        p.cwiseQuotient(Eigen::Vector3d(a * a, b * b, c * c)).norm();
    EXPECT_NEAR(e.k1[v] * e.k2[v], 1 / (abc2 * std::pow(h, 4)),
                1e-9 * e.k1[v] * e.k2[v])
        << v;
    EXPECT_NEAR(e.k1[v] + e.k2[v],
                (a * a + b * b + c * c - p.squaredNorm()) / (abc2 * h * h * h),
                1e-9 * e.k1[v])
        << v;
    EXPECT_GE(e.k1[v], e.k2[v]);
    EXPECT_NEAR(e.d1[v].norm(), 1, 1e-9);
    EXPECT_NEAR(e.d1[v].dot(e.d2[v]), 0, 1e-9);
  }
  const ShapeWithCurvature sphere = Ellipsoid(1, 2, 2, 2);
  for (int v = 0; v < sphere.mesh.num_vertices(); ++v) {
    EXPECT_NEAR(sphere.k1[v], 0.5, 1e-12);
    EXPECT_NEAR(sphere.k2[v], 0.5, 1e-12);
    EXPECT_EQ(sphere.d1[v], Eigen::Vector3d::Zero());  // umbilic everywhere
  }
  EXPECT_THROW(Ellipsoid(1, 1, 0, 1), InvalidInputError);
}

TEST(Hemisphere, CountsBoundaryOrientationAndShape) {
  for (int rings : {1, 2, 24}) {
    SCOPED_TRACE(rings);
    const ShapeWithCurvature shape = Hemisphere(rings, 2);
    ASSERT_EQ(shape.mesh.num_vertices(), 1 + 3 * rings * (rings + 1));
    EXPECT_EQ(shape.mesh.num_faces(), 6 * rings * rings);
    EXPECT_TRUE(ValidateMesh(shape.mesh).ok());
    const MeshStatistics stats = ComputeMeshStatistics(shape.mesh);
    EXPECT_EQ(stats.boundary_loops, 1);
    EXPECT_EQ(stats.boundary_edges, 6 * rings);
    EXPECT_EQ(stats.genus, 0);
    EXPECT_GT(stats.min_angle_degrees, 25);
    for (int v = 0; v < shape.mesh.num_vertices(); ++v) {
      EXPECT_NEAR(shape.mesh.vertex(v).norm(), 2, 1e-12);
      EXPECT_GE(shape.mesh.vertex(v).z(), -1e-12);
      EXPECT_EQ(shape.k1[v], 0.5);
      EXPECT_EQ(shape.k2[v], 0.5);
    }
    for (const auto& f : shape.mesh.faces) {  // outward: along the centroid
      const Eigen::Vector3d a = shape.mesh.vertex(f[0]),
                            b = shape.mesh.vertex(f[1]),
                            c = shape.mesh.vertex(f[2]);
      EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0);
    }
  }
  EXPECT_THROW(Hemisphere(0, 1), InvalidInputError);
  EXPECT_THROW(Hemisphere(4, 0), InvalidInputError);
}

TEST(Torus, TopologyAndCurvature) {
  const double R = 3, r = 1;
  const ShapeWithCurvature shape = Torus(R, r, 48, 24);
  EXPECT_EQ(shape.mesh.num_vertices(), 48 * 24);
  EXPECT_TRUE(ValidateMesh(shape.mesh).ok());
  EXPECT_EQ(ComputeMeshStatistics(shape.mesh).genus, 1);
  EXPECT_GT(SignedVolume(shape.mesh), 0);
  EXPECT_NEAR(SignedVolume(shape.mesh), 2 * kPi * kPi * R * r * r,
              0.05 * 2 * kPi * kPi * R);
  for (int v = 0; v < shape.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = shape.mesh.vertex(v);
    const double rho = std::hypot(p.x(), p.y());
    EXPECT_NEAR(std::hypot(rho - R, p.z()), r, 1e-12);
    const Eigen::Vector3d center = R * Eigen::Vector3d(p.x(), p.y(), 0) / rho;
    const Eigen::Vector3d normal = (p - center).normalized();
    ExpectUnitOrthogonalTangents(shape, v, normal);
    // κ2 = cos v / (R + r cos v) with cos v = (ρ − R) / r.
    const double cos_v = (rho - R) / r;
    EXPECT_NEAR(shape.k2[v], cos_v / (R + r * cos_v), 1e-12);
    EXPECT_EQ(shape.k1[v], 1 / r);
    EXPECT_GE(shape.k1[v], shape.k2[v]);
  }
  // Outer equator: both convex; inner equator: saddle.
  EXPECT_NEAR(shape.k2[0], 1 / (R + r), 1e-12);
  EXPECT_NEAR(shape.k2[12], -1 / (R - r), 1e-12);
}

TEST(OpenCylinder, TopologyCurvatureAndDirections) {
  const ShapeWithCurvature shape = OpenCylinder(0.5, 3, 32, 10);
  EXPECT_EQ(shape.mesh.num_vertices(), 32 * 11);
  EXPECT_TRUE(ValidateMesh(shape.mesh).ok());
  const MeshStatistics stats = ComputeMeshStatistics(shape.mesh);
  EXPECT_EQ(stats.boundary_loops, 2);
  EXPECT_EQ(stats.genus, 0);
  for (int v = 0; v < shape.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = shape.mesh.vertex(v);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.5, 1e-12);
    const Eigen::Vector3d normal(p.x() / 0.5, p.y() / 0.5, 0);
    ExpectUnitOrthogonalTangents(shape, v, normal);
    EXPECT_EQ(shape.k1[v], 2);
    EXPECT_EQ(shape.k2[v], 0);
    // Maximal curvature around the axis, none along it.
    EXPECT_NEAR(std::abs(shape.d2[v].z()), 1, 1e-12);
    EXPECT_NEAR(shape.d1[v].z(), 0, 1e-12);
  }
  // Outward: the normal of face 0 points away from the axis.
  const auto& f = shape.mesh.faces[0];
  const Eigen::Vector3d a = shape.mesh.vertex(f[0]);
  const Eigen::Vector3d n =
      (shape.mesh.vertex(f[1]) - a).cross(shape.mesh.vertex(f[2]) - a);
  EXPECT_GT(n.dot(Eigen::Vector3d(a.x(), a.y(), 0)), 0);
}

TEST(HeightFunction, MountainRangeDerivativesAndPeak) {
  // The sum's gradient and Hessian against central differences of its
  // value and gradient, and the main peak as the highest grid point.
  const HeightFunction f = MountainRange();
  const double h = 1e-5;
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(0.1, -0.05), Eigen::Vector2d(-0.3, 0.2),
        Eigen::Vector2d(0.6, 0.5), Eigen::Vector2d(-0.9, -0.7)}) {
    const Eigen::Vector2d dx(h, 0), dy(0, h);
    const Eigen::Vector2d gradient(
        (f.value(p.x() + h, p.y()) - f.value(p.x() - h, p.y())) / (2 * h),
        (f.value(p.x(), p.y() + h) - f.value(p.x(), p.y() - h)) / (2 * h));
    EXPECT_LT((f.gradient(p.x(), p.y()) - gradient).norm(), 1e-8);
    Eigen::Matrix2d hessian;
    hessian.col(0) =
        (f.gradient(p.x() + h, p.y()) - f.gradient(p.x() - h, p.y())) / (2 * h);
    hessian.col(1) =
        (f.gradient(p.x(), p.y() + h) - f.gradient(p.x(), p.y() - h)) / (2 * h);
    EXPECT_LT((f.hessian(p.x(), p.y()) - hessian).norm(), 1e-6);
  }
  const Mesh terrain = HeightField(f, 1, 40).mesh;
  int peak = 0;
  for (int v = 0; v < terrain.num_vertices(); ++v)
    if (terrain.vertex(v).z() > terrain.vertex(peak).z()) peak = v;
  EXPECT_NEAR(terrain.vertex(peak).x(), 0.1, 0.05);
  EXPECT_NEAR(terrain.vertex(peak).y(), -0.05, 0.05);
  EXPECT_GT(terrain.vertex(peak).z(), 0.6);
}

TEST(HeightField, GaussianBumpCurvature) {
  const double height = 0.8, width = 0.5;
  const HeightFunction bump = GaussianBump(height, width);
  const ShapeWithCurvature shape = HeightField(bump, 1.5, 30);
  EXPECT_EQ(shape.mesh.num_vertices(), 31 * 31);
  EXPECT_TRUE(ValidateMesh(shape.mesh).ok());
  EXPECT_EQ(ComputeMeshStatistics(shape.mesh).boundary_loops, 1);
  // The top (grid centre) is convex and umbilic: κ = height / width².
  const int top = 15 * 31 + 15;
  EXPECT_NEAR(shape.mesh.vertex(top).z(), height, 1e-15);
  EXPECT_NEAR(shape.k1[top], height / (width * width), 1e-12);
  EXPECT_NEAR(shape.k2[top], height / (width * width), 1e-12);
  EXPECT_EQ(shape.d1[top], Eigen::Vector3d::Zero());
  // Upward face normals.
  for (const auto& f : shape.mesh.faces) {
    const Eigen::Vector3d a = shape.mesh.vertex(f[0]);
    EXPECT_GT(
        (shape.mesh.vertex(f[1]) - a).cross(shape.mesh.vertex(f[2]) - a).z(),
        0);
  }
  // Against finite differences of the normal: moving along a unit principal
  // direction d, the upward normal turns by κ d (convex positive).
  const double h = 1e-5;
  auto normal = [&](double x, double y) {
    const Eigen::Vector2d g = bump.gradient(x, y);
    return Eigen::Vector3d(-g.x(), -g.y(), 1).normalized();
  };
  for (int v : {3 * 31 + 20, 10 * 31 + 4, 22 * 31 + 17}) {
    const Eigen::Vector3d p = shape.mesh.vertex(v);
    ExpectUnitOrthogonalTangents(shape, v, normal(p.x(), p.y()));
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d d = k == 0 ? shape.d1[v] : shape.d2[v];
      const Eigen::Vector3d dn =
          (normal(p.x() + h * d.x(), p.y() + h * d.y()) -
           normal(p.x() - h * d.x(), p.y() - h * d.y())) /
          (2 * h);
      EXPECT_NEAR(dn.dot(d), k == 0 ? shape.k1[v] : shape.k2[v], 1e-6) << v;
    }
    EXPECT_GE(shape.k1[v], shape.k2[v]);
  }
}

TEST(ProceduralShapes, RefuseBadParameters) {
  EXPECT_THROW(Icosphere(-1, 1), InvalidInputError);
  EXPECT_THROW(Icosphere(2, 0), InvalidInputError);
  EXPECT_THROW(Torus(1, 2, 10, 10), InvalidInputError);
  EXPECT_THROW(OpenCylinder(1, 1, 2, 1), InvalidInputError);
  EXPECT_THROW(HeightField(GaussianBump(1, 1), 1, 0), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
