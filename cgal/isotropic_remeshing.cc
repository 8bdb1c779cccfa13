#include "cdsp/cgal/isotropic_remeshing.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <cmath>
#include <string>

#include "cdsp/cgal/cgal_surface.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"

namespace cdsp {

namespace pmp = CGAL::Polygon_mesh_processing;

namespace {

// Holes shorter around than this many target edge lengths are closed
// before remeshing: their border edges, kept as they are, would leave
// slivers beside them (a 10k-vertex dragon has two of 0.006–0.07 around
// edges of 2.1).
constexpr double kSmallHolePerimeter = 3;

void CloseSmallHoles(cgal::SurfaceMesh& surface, double length) {
  std::vector<cgal::SurfaceMesh::Halfedge_index> holes;
  std::vector<bool> seen(surface.num_halfedges(), false);
  for (const auto h : surface.halfedges()) {
    if (!surface.is_border(h) || seen[h.idx()]) continue;
    double perimeter = 0;
    for (const auto b : CGAL::halfedges_around_face(h, surface)) {
      seen[b.idx()] = true;
      perimeter += std::sqrt(CGAL::squared_distance(
          surface.point(surface.source(b)), surface.point(surface.target(b))));
    }
    if (perimeter < kSmallHolePerimeter * length) holes.push_back(h);
  }
  for (const auto h : holes)
    pmp::triangulate_hole(surface, h, CGAL::Emptyset_iterator());
}

}  // namespace

Mesh RemeshIsotropic(const Mesh& mesh, const RemeshOptions& options) {
  if (!(options.edge_length >= 0) || !std::isfinite(options.edge_length))
    throw InvalidInputError("remesh: the edge length must be finite and >= 0");
  if (options.iterations < 1)
    throw InvalidInputError("remesh: iterations must be at least 1");
  if (!(options.feature_angle_degrees > 0 &&
        options.feature_angle_degrees <= 180))
    throw InvalidInputError("remesh: the feature angle must be in (0, 180]");
  if (mesh.faces.empty())
    throw InvalidInputError("remesh: the mesh has no face");
  const double length =
      options.edge_length > 0 ? options.edge_length : MeanEdgeLength(mesh);
  cgal::SurfaceMesh surface = cgal::ToSurfaceMesh(mesh);
  CloseSmallHoles(surface, length);
  auto creases =
      surface.add_property_map<cgal::SurfaceMesh::Edge_index, bool>("e:crease",
                                                                     false)
          .first;
  if (options.feature_angle_degrees < 180)
    pmp::detect_sharp_edges(surface, options.feature_angle_degrees, creases);
  // Borders and creases are split first so that the remeshing's own length
  // rule holds along them (it refines them no further).
  std::vector<cgal::SurfaceMesh::Edge_index> kept;
  for (const auto e : surface.edges())
    if (creases[e] || surface.is_border(e)) {
      creases[e] = true;
      kept.push_back(e);
    }
  pmp::split_long_edges(kept, length, surface,
                        CGAL::parameters::edge_is_constrained_map(creases));
  pmp::isotropic_remeshing(
      surface.faces(), length, surface,
      CGAL::parameters::number_of_iterations(options.iterations)
          .edge_is_constrained_map(creases)
          .number_of_relaxation_steps(3));
  return cgal::FromSurfaceMesh(surface);
}

}  // namespace cdsp
