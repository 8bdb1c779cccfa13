// Union-find, against components found by a plain search.
#include "cdsp/core/disjoint_sets.h"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace cdsp::internal {
namespace {

TEST(DisjointSets, SameSetExactlyWhenConnected) {
  const int n = 200;
  std::mt19937 random(7);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<std::pair<int, int>> joined;
  for (int k = 0; k < 150; ++k) joined.emplace_back(pick(random), pick(random));
  DisjointSets sets(n);
  for (const auto& [a, b] : joined) sets.Union(a, b);
  // The components again, by repeated relabelling until nothing changes.
  std::vector<int> label(n);
  for (int v = 0; v < n; ++v) label[v] = v;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [a, b] : joined) {
      const int low = std::min(label[a], label[b]);
      for (int v : {a, b}) {
        if (label[v] == low) continue;
        const int old = label[v];
        for (int& l : label)
          if (l == old) l = low;
        changed = true;
      }
    }
  }
  int components = 0;
  for (int v = 0; v < n; ++v) {
    components += sets.Find(v) == v;
    for (int w = 0; w < n; w += 7)
      EXPECT_EQ(sets.Find(v) == sets.Find(w), label[v] == label[w])
          << v << " " << w;
  }
  int labels = 0;
  for (int v = 0; v < n; ++v) labels += label[v] == v;
  EXPECT_EQ(components, labels);
  EXPECT_GT(components, 1);
  EXPECT_LT(components, n);
}

}  // namespace
}  // namespace cdsp::internal
