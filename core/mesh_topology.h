#ifndef CDSP_CORE_MESH_TOPOLOGY_H_
#define CDSP_CORE_MESH_TOPOLOGY_H_

#include <array>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// An edge with the two faces that share it: the hinge whose dihedral
/// angle the curvature tensor measures.
struct TopologyEdge {
  int from;       ///< first endpoint, in the direction face0 traverses the edge
  int to;         ///< second endpoint
  int face0;      ///< the face that runs from → to
  int face1;      ///< the face that runs to → from; −1 on the boundary
  int opposite0;  ///< the vertex of face0 not on the edge
  int opposite1;  ///< the vertex of face1 not on the edge; −1 on the boundary
  bool is_boundary() const { return face1 < 0; }
};

/// Adjacency of a manifold, consistently oriented triangle mesh on flat
/// arrays (compressed rows). It depends on the faces only, so it stays
/// valid while vertices move.
struct MeshTopology {
  int num_vertices = 0;
  std::vector<std::array<int, 3>> faces;  ///< a copy of the mesh's faces
  std::vector<TopologyEdge> edges;
  /// Faces around vertex v: vertex_faces[vertex_face_offsets[v] .. [v+1]).
  std::vector<int> vertex_face_offsets;
  std::vector<int> vertex_faces;
  /// Edges around vertex v: vertex_edges[vertex_edge_offsets[v] .. [v+1]).
  std::vector<int> vertex_edge_offsets;
  std::vector<int> vertex_edges;
  /// True for vertices on a boundary edge.
  std::vector<bool> boundary_vertex;

  int num_edges() const { return static_cast<int>(edges.size()); }
  /// The other endpoint of edge e seen from vertex v.
  int Neighbor(int e, int v) const {
    return edges[e].from == v ? edges[e].to : edges[e].from;
  }
};

/// Builds the topology of `mesh`. Throws InvalidInputError when an index is
/// out of range, a face uses a vertex twice, an edge has more than two
/// faces, or two faces traverse an edge the same way (ValidateMesh reports
/// all of these at once).
MeshTopology BuildTopology(const Mesh& mesh);

}  // namespace cdsp

#endif  // CDSP_CORE_MESH_TOPOLOGY_H_
