#include "cdsp/core/mesh_geometry.h"

#include <algorithm>
#include <cmath>

namespace cdsp {

Eigen::Vector3d FaceAreaVector(const Mesh& mesh, int f) {
  const auto& t = mesh.faces[f];
  const Eigen::Vector3d a = mesh.vertex(t[0]);
  return (mesh.vertex(t[1]) - a).cross(mesh.vertex(t[2]) - a);
}

double FaceArea(const Mesh& mesh, int f) {
  return 0.5 * FaceAreaVector(mesh, f).norm();
}

std::vector<double> BarycentricAreas(const Mesh& mesh) {
  std::vector<double> areas(mesh.num_vertices(), 0);
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const double third = FaceArea(mesh, f) / 3;
    for (int v : mesh.faces[f]) areas[v] += third;
  }
  return areas;
}

bool IsZeroAreaFace(const Mesh& mesh, int f) {
  const auto& t = mesh.faces[f];
  const Eigen::Vector3d a = mesh.vertex(t[0]), b = mesh.vertex(t[1]),
                        c = mesh.vertex(t[2]);
  const double longest = std::max(
      {(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > kZeroAreaRatio * longest);
}

double AngleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& w) {
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

double MeanEdgeLength(const Mesh& mesh) {
  double sum = 0;
  long count = 0;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      // Each interior edge is seen twice, a border edge once: the mean over
      // half-edges weighs them alike enough for a target length.
      sum += (mesh.vertex(f[k]) - mesh.vertex(f[(k + 1) % 3])).norm();
      ++count;
    }
  return count ? sum / static_cast<double>(count) : 0;
}

double SmallestCornerDegrees(const Mesh& mesh, int f) {
  const auto& c = mesh.faces[f];
  double smallest = kPi;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d p = mesh.vertex(c[k]);
    smallest = std::min(smallest, AngleBetween(mesh.vertex(c[(k + 1) % 3]) - p,
                                               mesh.vertex(c[(k + 2) % 3]) - p));
  }
  return smallest * kDegreesPerRadian;
}

double SmallestAngleDegrees(const Mesh& mesh) {
  double smallest = 180;
  for (int f = 0; f < mesh.num_faces(); ++f)
    smallest = std::min(smallest, SmallestCornerDegrees(mesh, f));
  return smallest;
}

Eigen::AlignedBox3d UsedBoundingBox(const Mesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& f : mesh.faces)
    for (int v : f) box.extend(mesh.vertex(v));
  return box;
}

}  // namespace cdsp
