#include "curvature/procedural_shapes.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "curvature/errors.h"

namespace cdsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

HeightFunction GaussianBump(double height, double width) {
  Require(width > 0, "GaussianBump: width must be positive");
  const double s2 = width * width;
  HeightFunction f;
  f.value = [=](double x, double y) {
    return height * std::exp(-(x * x + y * y) / (2 * s2));
  };
  f.gradient = [=](double x, double y) {
    const double g = height * std::exp(-(x * x + y * y) / (2 * s2));
    return Eigen::Vector2d(-g * x / s2, -g * y / s2);
  };
  f.hessian = [=](double x, double y) {
    const double g = height * std::exp(-(x * x + y * y) / (2 * s2));
    Eigen::Matrix2d h;
    h << x * x / (s2 * s2) - 1 / s2, x * y / (s2 * s2), x * y / (s2 * s2),
        y * y / (s2 * s2) - 1 / s2;
    return Eigen::Matrix2d(g * h);
  };
  return f;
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
