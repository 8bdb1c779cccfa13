#include "cdsp/cgal/surface_location.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <Eigen/Dense>
#include <algorithm>

#include "cdsp/cgal/cgal_surface.h"
#include "cdsp/core/errors.h"

namespace cdsp {

namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<cgal::SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<cgal::Kernel, Primitive>>;

// The weights of `p` (a point of triangle a, b, c or near it) as the
// triangle's closest point to it: the plane's barycentric coordinates, a
// corner's or an edge's where they fall outside.
std::array<double, 3> Weights(const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c,
                              const Eigen::Vector3d& p) {
  const Eigen::Vector3d u = b - a, v = c - a, w = p - a;
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v);
  const double det = uu * vv - uv * uv;
  if (!(det > 0)) return {1, 0, 0};  // a face of no area: its first corner
  double s = (vv * u.dot(w) - uv * v.dot(w)) / det;
  double t = (uu * v.dot(w) - uv * u.dot(w)) / det;
  s = std::clamp(s, 0.0, 1.0);
  t = std::clamp(t, 0.0, 1.0);
  if (s + t > 1) {
    const double sum = s + t;
    s /= sum;
    t /= sum;
  }
  return {1 - s - t, s, t};
}

}  // namespace

std::vector<SurfacePoint> LocateOnSurface(const Mesh& surface,
                                          const std::vector<double>& points) {
  if (surface.faces.empty())
    throw InvalidInputError("locating points: the surface has no face");
  const cgal::SurfaceMesh graph = cgal::ToSurfaceMesh(surface);
  Tree tree(graph.faces().begin(), graph.faces().end(), graph);
  tree.accelerate_distance_queries();
  const int n = static_cast<int>(points.size() / 3);
  std::vector<SurfacePoint> located(n);
  for (int i = 0; i < n; ++i) {
    const cgal::Point query(points[3 * i], points[3 * i + 1],
                            points[3 * i + 2]);
    const auto [closest, face] = tree.closest_point_and_primitive(query);
    SurfacePoint& s = located[i];
    // Faces were added in order, so the face index is the Mesh's.
    s.face = static_cast<int>(face.idx());
    const auto& c = surface.faces[s.face];
    s.weights = Weights(surface.vertex(c[0]), surface.vertex(c[1]),
                        surface.vertex(c[2]),
                        Eigen::Vector3d(closest.x(), closest.y(), closest.z()));
  }
  return located;
}

void InterpolateAt(const Mesh& surface, const SurfacePoint& point,
                   const double* values, int stride, double* out) {
  const auto& c = surface.faces[point.face];
  for (int j = 0; j < stride; ++j) {
    out[j] = 0;
    for (int k = 0; k < 3; ++k)
      out[j] += point.weights[k] * values[stride * c[k] + j];
  }
}

}  // namespace cdsp
