#include "cdsp/core/procedural_shapes.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"

namespace cdsp {
namespace {

void Require(bool condition, const std::string& message) {
  if (!condition) throw InvalidInputError(message);
}

void AddVertex(ShapeWithCurvature& shape, const Eigen::Vector3d& p, double k1,
               double k2, const Eigen::Vector3d& d1,
               const Eigen::Vector3d& d2) {
  shape.mesh.positions.insert(shape.mesh.positions.end(),
                              {p.x(), p.y(), p.z()});
  shape.k1.push_back(k1);
  shape.k2.push_back(k2);
  shape.d1.push_back(d1);
  shape.d2.push_back(d2);
}

// Two counter-clockwise triangles for the grid square whose corners are
// (i, j), (i+1, j), (i+1, j+1), (i, j+1) in a positively oriented
// parametrization.
void AddQuad(Mesh& mesh, int v00, int v10, int v11, int v01) {
  mesh.faces.push_back({v00, v10, v11});
  mesh.faces.push_back({v00, v11, v01});
}

}  // namespace

ShapeWithCurvature Icosphere(int subdivisions, double radius) {
  Require(subdivisions >= 0 && subdivisions <= 9,
          "Icosphere: subdivisions must be in [0, 9], got " +
              std::to_string(subdivisions));
  Require(radius > 0, "Icosphere: radius must be positive");

  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = {{-1, t, 0},  {1, t, 0},   {-1, -t, 0},
                                         {1, -t, 0},  {0, -1, t},  {0, 1, t},
                                         {0, -1, -t}, {0, 1, -t},  {t, 0, -1},
                                         {t, 0, 1},   {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : points) p.normalize();

  for (int level = 0; level < subdivisions; ++level) {
    std::unordered_map<std::uint64_t, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const std::uint64_t key =
          (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
      auto [it, inserted] = midpoints.emplace(key, int(points.size()));
      if (inserted) points.push_back((points[a] + points[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> split;
    split.reserve(4 * faces.size());
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]);
      const int bc = midpoint(f[1], f[2]);
      const int ca = midpoint(f[2], f[0]);
      split.push_back({f[0], ab, ca});
      split.push_back({f[1], bc, ab});
      split.push_back({f[2], ca, bc});
      split.push_back({ab, bc, ca});
    }
    faces.swap(split);
  }

  ShapeWithCurvature shape;
  for (const auto& p : points) {
    AddVertex(shape, radius * p, 1 / radius, 1 / radius,
              Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  shape.mesh.faces = std::move(faces);
  return shape;
}

ShapeWithCurvature Ellipsoid(int subdivisions, double a, double b,
                             double c) {
  Require(a > 0 && b > 0 && c > 0,
          "Ellipsoid: the semi-axes must be positive");
  ShapeWithCurvature shape = Icosphere(subdivisions, 1);
  const Eigen::Vector3d axes(a, b, c);
  const Eigen::Matrix3d hessian =
      Eigen::Vector3d(2 / (a * a), 2 / (b * b), 2 / (c * c)).asDiagonal();
  for (int v = 0; v < shape.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = shape.mesh.vertex(v).cwiseProduct(axes);
    for (int k = 0; k < 3; ++k) shape.mesh.positions[3 * v + k] = p[k];
    const Eigen::Vector3d gradient = hessian * p;
    const Eigen::Vector3d n = gradient.normalized();
    const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - n * n.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
        tangent * hessian * tangent / gradient.norm());
    // Ascending eigenvalues: 0 (the normal's) first, then κ2, κ1 (> 0).
    shape.k2[v] = solver.eigenvalues()[1];
    shape.k1[v] = solver.eigenvalues()[2];
    const bool umbilic = shape.k1[v] - shape.k2[v] < 1e-12 * shape.k1[v];
    shape.d2[v] = umbilic ? Eigen::Vector3d::Zero()
                          : Eigen::Vector3d(solver.eigenvectors().col(1));
    shape.d1[v] = umbilic ? Eigen::Vector3d::Zero()
                          : Eigen::Vector3d(solver.eigenvectors().col(2));
  }
  return shape;
}

ShapeWithCurvature Hemisphere(int rings, double radius) {
  Require(
      rings >= 1 && rings <= 2000,
      "Hemisphere: rings must be in [1, 2000], got " + std::to_string(rings));
  Require(radius > 0, "Hemisphere: radius must be positive");
  ShapeWithCurvature shape;
  auto add = [&](double polar, double azimuth) {
    const Eigen::Vector3d p(std::sin(polar) * std::cos(azimuth),
                            std::sin(polar) * std::sin(azimuth),
                            std::cos(polar));
    AddVertex(shape, radius * p, 1 / radius, 1 / radius,
              Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  };
  add(0, 0);
  for (int i = 1; i <= rings; ++i)
    for (int k = 0; k < 6 * i; ++k)
      add(0.5 * kPi * i / rings, 2 * kPi * k / (6 * i));
  // Ring i starts at vertex 1 + 3i(i − 1).
  auto at = [](int ring, int k) {
    return ring == 0 ? 0 : 1 + 3 * ring * (ring - 1) + k % (6 * ring);
  };
  for (int k = 0; k < 6; ++k)
    shape.mesh.faces.push_back({0, at(1, k), at(1, k + 1)});
  // Between ring i (inner, n_a vertices) and ring i + 1 (n_b), walk both
  // by azimuth and close a triangle on whichever vertex comes next; seen
  // from outside, azimuth runs counter-clockwise, so the faces face out.
  for (int i = 1; i < rings; ++i) {
    const int n_a = 6 * i, n_b = 6 * (i + 1);
    for (int a = 0, b = 0; a < n_a || b < n_b;) {
      if (b < n_b && (a == n_a || (b + 1) * n_a <= (a + 1) * n_b)) {
        shape.mesh.faces.push_back({at(i, a), at(i + 1, b), at(i + 1, b + 1)});
        ++b;
      } else {
        shape.mesh.faces.push_back({at(i, a), at(i + 1, b), at(i, a + 1)});
        ++a;
      }
    }
  }
  return shape;
}

ShapeWithCurvature Torus(double major_radius, double minor_radius,
                         int major_segments, int minor_segments) {
  Require(minor_radius > 0 && major_radius > minor_radius,
          "Torus: need major_radius > minor_radius > 0");
  Require(major_segments >= 3 && minor_segments >= 3,
          "Torus: need at least 3 segments each way");
  const double R = major_radius, r = minor_radius;
  ShapeWithCurvature shape;
  for (int i = 0; i < major_segments; ++i) {
    const double u = 2 * kPi * i / major_segments;
    for (int j = 0; j < minor_segments; ++j) {
      const double v = 2 * kPi * j / minor_segments;
      const Eigen::Vector3d p((R + r * std::cos(v)) * std::cos(u),
                              (R + r * std::cos(v)) * std::sin(u),
                              r * std::sin(v));
      const Eigen::Vector3d along_minor(
          -std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v));
      const Eigen::Vector3d along_major(-std::sin(u), std::cos(u), 0);
      AddVertex(shape, p, 1 / r, std::cos(v) / (R + r * std::cos(v)),
                along_minor, along_major);
    }
  }
  auto index = [&](int i, int j) {
    return (i % major_segments) * minor_segments + (j % minor_segments);
  };
  for (int i = 0; i < major_segments; ++i) {
    for (int j = 0; j < minor_segments; ++j) {
      AddQuad(shape.mesh, index(i, j), index(i + 1, j), index(i + 1, j + 1),
              index(i, j + 1));
    }
  }
  return shape;
}

ShapeWithCurvature OpenCylinder(double radius, double height, int around,
                                int along) {
  Require(radius > 0 && height > 0, "OpenCylinder: need positive sizes");
  Require(around >= 3 && along >= 1,
          "OpenCylinder: need around >= 3 and along >= 1");
  ShapeWithCurvature shape;
  for (int j = 0; j <= along; ++j) {
    const double z = -height / 2 + height * j / along;
    for (int i = 0; i < around; ++i) {
      const double u = 2 * kPi * i / around;
      AddVertex(shape, {radius * std::cos(u), radius * std::sin(u), z},
                1 / radius, 0, {-std::sin(u), std::cos(u), 0}, {0, 0, 1});
    }
  }
  auto index = [&](int i, int j) { return j * around + (i % around); };
  for (int j = 0; j < along; ++j) {
    for (int i = 0; i < around; ++i) {
      AddQuad(shape.mesh, index(i, j), index(i + 1, j), index(i + 1, j + 1),
              index(i, j + 1));
    }
  }
  return shape;
}

HeightFunction GaussianBump(double height, double width,
                            const Eigen::Vector2d& center) {
  Require(width > 0, "GaussianBump: width must be positive");
  const double s2 = width * width;
  auto bump = [=](double x, double y) {
    const Eigen::Vector2d d = Eigen::Vector2d(x, y) - center;
    return std::make_pair(d, height * std::exp(-d.squaredNorm() / (2 * s2)));
  };
  HeightFunction f;
  f.value = [=](double x, double y) { return bump(x, y).second; };
  f.gradient = [=](double x, double y) {
    const auto [d, g] = bump(x, y);
    return Eigen::Vector2d(-g * d / s2);
  };
  f.hessian = [=](double x, double y) {
    const auto [d, g] = bump(x, y);
    return Eigen::Matrix2d(
        g * (d * d.transpose() / (s2 * s2) - Eigen::Matrix2d::Identity() / s2));
  };
  return f;
}

HeightFunction SumOf(std::vector<HeightFunction> terms) {
  auto shared =
      std::make_shared<const std::vector<HeightFunction>>(std::move(terms));
  HeightFunction f;
  f.value = [shared](double x, double y) {
    double sum = 0;
    for (const HeightFunction& t : *shared) sum += t.value(x, y);
    return sum;
  };
  f.gradient = [shared](double x, double y) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const HeightFunction& t : *shared) sum += t.gradient(x, y);
    return sum;
  };
  f.hessian = [shared](double x, double y) {
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    for (const HeightFunction& t : *shared) sum += t.hessian(x, y);
    return sum;
  };
  return f;
}

HeightFunction MountainRange() {
  std::vector<HeightFunction> terms = {GaussianBump(0.6, 0.22, {0.1, -0.05}),
                                       GaussianBump(0.3, 0.15, {-0.5, 0.45}),
                                       GaussianBump(0.25, 0.12, {0.55, 0.55}),
                                       GaussianBump(0.12, 0.3, {-0.45, -0.5})};
  // Knolls on the flanks: small features for edits to work on.
  const double knolls[][2] = {{-0.2, -0.35}, {0.35, -0.3},  {0.4, 0.15},
                              {-0.15, 0.3},  {-0.6, -0.05}, {0.7, -0.6},
                              {0.05, 0.65},  {-0.75, 0.75}};
  for (const auto& c : knolls)
    terms.push_back(GaussianBump(0.04, 0.06, {c[0], c[1]}));
  return SumOf(std::move(terms));
}

ShapeWithCurvature HeightField(const HeightFunction& f, double half_extent,
                               int resolution) {
  Require(half_extent > 0 && resolution >= 1,
          "HeightField: need half_extent > 0 and resolution >= 1");
  ShapeWithCurvature shape;
  const int n = resolution + 1;
  for (int j = 0; j < n; ++j) {
    const double y = -half_extent + 2 * half_extent * j / resolution;
    for (int i = 0; i < n; ++i) {
      const double x = -half_extent + 2 * half_extent * i / resolution;
      const Eigen::Vector2d g = f.gradient(x, y);
      // First fundamental form I and second fundamental form II of the
      // graph, II taken with respect to the upward normal.
      Eigen::Matrix2d first;
      first << 1 + g.x() * g.x(), g.x() * g.y(), g.x() * g.y(),
          1 + g.y() * g.y();
      const double w = std::sqrt(1 + g.squaredNorm());
      const Eigen::Matrix2d second = f.hessian(x, y) / w;
      // II t = λ I t. The surface bends away from the upward normal where
      // λ < 0, which this library calls convex: κ = −λ.
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(second,
                                                                       first);
      const Eigen::Vector2d lambda = solver.eigenvalues();  // ascending
      auto tangent = [&](int k) {
        const Eigen::Vector2d t = solver.eigenvectors().col(k);
        return Eigen::Vector3d(t.x(), t.y(), t.x() * g.x() + t.y() * g.y())
            .normalized();
      };
      const bool umbilic =
          std::abs(lambda(1) - lambda(0)) <= 1e-12 * (1 + std::abs(lambda(0)));
      AddVertex(shape, {x, y, f.value(x, y)}, -lambda(0), -lambda(1),
                umbilic ? Eigen::Vector3d::Zero() : tangent(0),
                umbilic ? Eigen::Vector3d::Zero() : tangent(1));
    }
  }
  for (int j = 0; j < resolution; ++j) {
    for (int i = 0; i < resolution; ++i) {
      AddQuad(shape.mesh, j * n + i, j * n + i + 1, (j + 1) * n + i + 1,
              (j + 1) * n + i);
    }
  }
  return shape;
}

}  // namespace cdsp
