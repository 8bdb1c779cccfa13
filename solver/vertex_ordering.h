#ifndef CDSP_SOLVER_VERTEX_ORDERING_H_
#define CDSP_SOLVER_VERTEX_ORDERING_H_

#include <vector>

namespace cdsp {

/// Which vertices the normal matrix JᵀJ couples: u and w are adjacent when
/// some residual depends on both. One 3×3 block of JᵀJ per edge, so a
/// fill-reducing order of this graph is one of the Cholesky factor.
/// Compressed rows, sorted, no self loops.
struct CouplingGraph {
  std::vector<int> offsets{0};
  std::vector<int> neighbours;

  int num_vertices() const { return static_cast<int>(offsets.size()) - 1; }
  int degree(int v) const { return offsets[v + 1] - offsets[v]; }
};

/// The coupling graph of residuals given as vertex lists (compressed rows:
/// residual r depends on residual_vertices[residual_offsets[r] ..
/// residual_offsets[r + 1]]), over vertices 0 .. num_vertices - 1.
CouplingGraph BuildCouplingGraph(int num_vertices,
                                 const std::vector<int>& residual_offsets,
                                 const std::vector<int>& residual_vertices);

/// Nested dissection of the graph (METIS, through CHOLMOD) with its
/// elimination tree postordered: the position of each vertex in the
/// elimination order. When `factor_nonzeros` is given, it receives the
/// non-zeros of the graph's Cholesky factor in that order (diagonal
/// included; CHOLMOD's symbolic count).
std::vector<int> NestedDissectionPositions(const CouplingGraph& graph,
                                           double* factor_nonzeros = nullptr);

}  // namespace cdsp

#endif  // CDSP_SOLVER_VERTEX_ORDERING_H_
