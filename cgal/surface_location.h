#ifndef CDSP_CGAL_SURFACE_LOCATION_H_
#define CDSP_CGAL_SURFACE_LOCATION_H_

// Closest points on a triangle surface (an AABB tree of its faces), as a
// face and barycentric weights: what carries values from one mesh of a
// surface to another mesh of the same surface.

#include <array>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// A point of a surface: face `face` of it, at `weights` of the face's
/// corners (in the face's order; non-negative, summing to 1).
struct SurfacePoint {
  int face = -1;
  std::array<double, 3> weights{};
};

/// For each point of `points` (x, y, z triples), the closest point of
/// `surface`. Throws InvalidInputError when `surface` has no face.
std::vector<SurfacePoint> LocateOnSurface(const Mesh& surface,
                                          const std::vector<double>& points);

/// `values` (`stride` numbers per vertex of `surface`) at `point`: the
/// weighted mean of its face's corners' values, written to `out` (`stride`
/// numbers).
void InterpolateAt(const Mesh& surface, const SurfacePoint& point,
                   const double* values, int stride, double* out);

}  // namespace cdsp

#endif  // CDSP_CGAL_SURFACE_LOCATION_H_
