#include "cdsp/core/edge_incidence.h"

#include <algorithm>

namespace cdsp {

EdgeIncidence BuildEdgeIncidence(const Mesh& mesh) {
  // Bucket every face side by its lower vertex (a counting sort, O(F)),
  // then order each small bucket by the higher vertex. Buckets are filled
  // in face order and the insertion sort is stable, so an edge's uses stay
  // in face order.
  const int n = mesh.num_vertices();
  auto is_degenerate = [](const std::array<int, 3>& t) {
    return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
  };
  std::vector<int> bucket_offsets(n + 1, 0);
  for (const auto& t : mesh.faces) {
    if (is_degenerate(t)) continue;
    for (int c = 0; c < 3; ++c)
      ++bucket_offsets[std::min(t[c], t[(c + 1) % 3]) + 1];
  }
  for (int v = 0; v < n; ++v) bucket_offsets[v + 1] += bucket_offsets[v];

  struct Side {
    int high;
    EdgeUse use;
  };
  std::vector<Side> sides(bucket_offsets[n]);
  std::vector<int> fill(bucket_offsets.begin(), bucket_offsets.end() - 1);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.faces[f];
    if (is_degenerate(t)) continue;
    for (int c = 0; c < 3; ++c) {
      const int from = t[c], to = t[(c + 1) % 3];
      sides[fill[std::min(from, to)]++] = {std::max(from, to),
                                           EdgeUse{f, c, from < to}};
    }
  }

  EdgeIncidence incidence;
  incidence.uses.reserve(sides.size());
  incidence.edges.reserve(sides.size() / 2 + 1);
  incidence.use_offsets.reserve(sides.size() / 2 + 2);
  for (int low = 0; low < n; ++low) {
    const auto begin = sides.begin() + bucket_offsets[low];
    const auto end = sides.begin() + bucket_offsets[low + 1];
    for (auto i = begin; i != end;
         ++i) {  // insertion sort: stable, tiny buckets
      for (auto j = i; j != begin && (j - 1)->high > j->high; --j)
        std::iter_swap(j - 1, j);
    }
    for (auto i = begin; i != end; ++i) {
      if (i == begin || i->high != (i - 1)->high) {
        incidence.edges.push_back({low, i->high});
        incidence.use_offsets.push_back(
            static_cast<int>(incidence.uses.size()));
      }
      incidence.uses.push_back(i->use);
    }
  }
  incidence.use_offsets.push_back(static_cast<int>(incidence.uses.size()));
  return incidence;
}

}  // namespace cdsp
