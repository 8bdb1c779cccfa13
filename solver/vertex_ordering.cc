#include "cdsp/solver/vertex_ordering.h"

#include <cholmod.h>

#include <algorithm>
#include <numeric>
#include <string>

#include "cdsp/core/errors.h"

namespace cdsp {

CouplingGraph BuildCouplingGraph(int num_vertices,
                                 const std::vector<int>& residual_offsets,
                                 const std::vector<int>& residual_vertices) {
  // Vertex → residuals, then per vertex the union of its residuals' vertices.
  std::vector<int> first(num_vertices + 1, 0);
  for (int v : residual_vertices) ++first[v + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<int> residuals_of(residual_vertices.size());
  std::vector<int> fill(first.begin(), first.end() - 1);
  const int num_residuals = static_cast<int>(residual_offsets.size()) - 1;
  for (int r = 0; r < num_residuals; ++r)
    for (int i = residual_offsets[r]; i < residual_offsets[r + 1]; ++i)
      residuals_of[fill[residual_vertices[i]]++] = r;

  CouplingGraph graph;
  graph.offsets.assign(1, 0);
  graph.offsets.reserve(num_vertices + 1);
  std::vector<int> seen(num_vertices, -1);
  for (int v = 0; v < num_vertices; ++v) {
    const std::size_t row = graph.neighbours.size();
    seen[v] = v;
    for (int k = first[v]; k < first[v + 1]; ++k) {
      const int r = residuals_of[k];
      for (int i = residual_offsets[r]; i < residual_offsets[r + 1]; ++i) {
        const int w = residual_vertices[i];
        if (seen[w] != v) {
          seen[w] = v;
          graph.neighbours.push_back(w);
        }
      }
    }
    std::sort(graph.neighbours.begin() + row, graph.neighbours.end());
    graph.offsets.push_back(static_cast<int>(graph.neighbours.size()));
  }
  return graph;
}

std::vector<int> NestedDissectionPositions(const CouplingGraph& graph,
                                           double* factor_nonzeros) {
  const int n = graph.num_vertices();
  std::vector<int> position(n);
  std::iota(position.begin(), position.end(), 0);
  if (factor_nonzeros != nullptr) *factor_nonzeros = n;
  if (n < 2 || graph.neighbours.empty()) return position;
  // CHOLMOD runs METIS and then postorders the elimination tree. The
  // postorder matters as much as the dissection: Ceres factorizes in the
  // order given, and supernodes form only from contiguous columns
  // (measured: 1.5× slower factorizations without it).
  cholmod_common common;
  cholmod_start(&common);
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_METIS;
  common.postorder = 1;
  common.supernodal = CHOLMOD_SIMPLICIAL;
  std::vector<int> offsets(graph.offsets), neighbours(graph.neighbours);
  cholmod_sparse pattern{};
  pattern.nrow = pattern.ncol = n;
  pattern.nzmax = neighbours.size();
  pattern.p = offsets.data();
  pattern.i = neighbours.data();
  pattern.stype = 1;  // symmetric: the upper part is read
  pattern.itype = CHOLMOD_INT;
  pattern.xtype = CHOLMOD_PATTERN;
  pattern.dtype = CHOLMOD_DOUBLE;
  pattern.sorted = 1;
  pattern.packed = 1;
  cholmod_factor* symbolic = cholmod_analyze(&pattern, &common);
  if (symbolic == nullptr) {
    const int status = common.status;
    cholmod_finish(&common);
    const std::string message =
        "CHOLMOD could not order the coupling graph (status " +
        std::to_string(status) + ")";
    if (status == CHOLMOD_OUT_OF_MEMORY) throw InsufficientMemoryError(message);
    throw Error(message);
  }
  const int* order = static_cast<const int*>(symbolic->Perm);
  for (int k = 0; k < n; ++k) position[order[k]] = k;
  if (factor_nonzeros != nullptr) *factor_nonzeros = common.lnz;
  cholmod_free_factor(&symbolic, &common);
  cholmod_finish(&common);
  return position;
}

}  // namespace cdsp
