#ifndef CDSP_CORE_DISJOINT_SETS_H_
#define CDSP_CORE_DISJOINT_SETS_H_

#include <numeric>
#include <utility>
#include <vector>

namespace cdsp::internal {

/// Union-find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void Union(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

}  // namespace cdsp::internal

#endif  // CDSP_CORE_DISJOINT_SETS_H_
