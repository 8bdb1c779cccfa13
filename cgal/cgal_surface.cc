#include "cdsp/cgal/cgal_surface.h"

#include <string>
#include <vector>

#include "cdsp/core/errors.h"

namespace cdsp::cgal {

SurfaceMesh ToSurfaceMesh(const Mesh& mesh) {
  SurfaceMesh surface;
  surface.reserve(mesh.num_vertices(), 3 * mesh.num_faces() / 2,
                  mesh.num_faces());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto p = mesh.vertex(v);
    surface.add_vertex(Point(p.x(), p.y(), p.z()));
  }
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& c = mesh.faces[f];
    const SurfaceMesh::Face_index added =
        surface.add_face(SurfaceMesh::Vertex_index(c[0]),
                         SurfaceMesh::Vertex_index(c[1]),
                         SurfaceMesh::Vertex_index(c[2]));
    if (added == SurfaceMesh::null_face())
      throw InvalidInputError(
          "face " + std::to_string(f) + " (" + std::to_string(c[0]) + ", " +
          std::to_string(c[1]) + ", " + std::to_string(c[2]) +
          ") makes an edge or vertex non-manifold: the surface cannot be "
          "remeshed");
  }
  return surface;
}

Mesh FromSurfaceMesh(const SurfaceMesh& surface) {
  Mesh mesh;
  std::vector<int> index(surface.num_vertices(), -1);  // removed ones too
  for (const SurfaceMesh::Vertex_index v : surface.vertices()) {
    if (surface.is_isolated(v)) continue;
    index[v.idx()] = mesh.num_vertices();
    const Point& p = surface.point(v);
    mesh.positions.insert(mesh.positions.end(), {p.x(), p.y(), p.z()});
  }
  for (const SurfaceMesh::Face_index f : surface.faces()) {
    std::array<int, 3> corners{};
    int k = 0;
    for (const SurfaceMesh::Vertex_index v :
         CGAL::vertices_around_face(surface.halfedge(f), surface))
      corners[k++] = index[v.idx()];
    mesh.faces.push_back(corners);
  }
  return mesh;
}

}  // namespace cdsp::cgal
