#ifndef CDSP_CORE_EDGE_INCIDENCE_H_
#define CDSP_CORE_EDGE_INCIDENCE_H_

#include <array>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// One face's use of an edge.
struct EdgeUse {
  int face;      ///< the face
  int corner;    ///< the edge runs from corner `corner` to `(corner+1) % 3`
  bool forward;  ///< true when the face traverses the edge from its lower
                 ///< vertex index to its higher one
};

/// The undirected edges of a triangle list with every face that uses each,
/// in compressed-row form. It makes no manifold assumption: an edge may have
/// one use (boundary), two (interior) or more (non-manifold), so it serves
/// validation as well as the curvature topology.
struct EdgeIncidence {
  /// Edge endpoints (a, b) with a < b, sorted lexicographically.
  std::vector<std::array<int, 2>> edges;
  /// The uses of edge e are uses[use_offsets[e] .. use_offsets[e + 1]).
  std::vector<int> use_offsets;
  std::vector<EdgeUse> uses;

  int num_edges() const { return static_cast<int>(edges.size()); }
  int num_uses(int e) const { return use_offsets[e + 1] - use_offsets[e]; }
  const EdgeUse& use(int e, int k) const { return uses[use_offsets[e] + k]; }
};

/// Builds the edge incidence of `mesh` in O(F log F). Faces that use a
/// vertex twice are degenerate and contribute no edges. Vertex indices must
/// be in range.
EdgeIncidence BuildEdgeIncidence(const Mesh& mesh);

}  // namespace cdsp

#endif  // CDSP_CORE_EDGE_INCIDENCE_H_
