#ifndef CDSP_CGAL_CGAL_SURFACE_H_
#define CDSP_CGAL_CGAL_SURFACE_H_

// The module's own bridge between Mesh and CGAL's Surface_mesh (internal:
// no public header includes CGAL).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "cdsp/core/mesh.h"

namespace cdsp::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

/// `mesh` as a Surface_mesh with the same vertex indices (unreferenced
/// vertices are kept, isolated). Throws InvalidInputError for a face CGAL
/// refuses (a non-manifold edge or vertex), naming it.
SurfaceMesh ToSurfaceMesh(const Mesh& mesh);

/// `surface` as a Mesh, its vertices renumbered in order, isolated ones
/// dropped.
Mesh FromSurfaceMesh(const SurfaceMesh& surface);

}  // namespace cdsp::cgal

#endif  // CDSP_CGAL_CGAL_SURFACE_H_
