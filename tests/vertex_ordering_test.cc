// The fill-reducing vertex order handed to the sparse Cholesky solver.
#include "cdsp/solver/vertex_ordering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <vector>

#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {
namespace {

TEST(CouplingGraph, JoinsTheVerticesOfEachResidual) {
  // Residuals {0, 1, 2} and {2, 3}; vertex 4 is in no residual.
  const CouplingGraph graph = BuildCouplingGraph(5, {0, 3, 5}, {0, 1, 2, 2, 3});
  ASSERT_EQ(graph.num_vertices(), 5);
  const auto row = [&](int v) {
    return std::vector<int>(graph.neighbours.begin() + graph.offsets[v],
                            graph.neighbours.begin() + graph.offsets[v + 1]);
  };
  EXPECT_EQ(row(0), (std::vector<int>{1, 2}));
  EXPECT_EQ(row(1), (std::vector<int>{0, 2}));
  EXPECT_EQ(row(2), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(row(3), (std::vector<int>{2}));
  EXPECT_EQ(graph.degree(4), 0);
}

// Non-zeros of the Cholesky factor when eliminating in `position` order
// (the elimination game: eliminating a vertex joins its later neighbours).
long FactorNonzeros(const CouplingGraph& graph,
                    const std::vector<int>& position) {
  const int n = graph.num_vertices();
  std::vector<std::set<int>> later(n);  // by position
  std::vector<int> vertex_at(n);
  for (int v = 0; v < n; ++v) vertex_at[position[v]] = v;
  for (int v = 0; v < n; ++v)
    for (int k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k)
      if (position[graph.neighbours[k]] > position[v])
        later[position[v]].insert(position[graph.neighbours[k]]);
  long nonzeros = 0;
  for (int p = 0; p < n; ++p) {
    nonzeros += static_cast<long>(later[p].size()) + 1;
    if (later[p].empty()) continue;
    const int parent = *later[p].begin();
    for (int q : later[p])
      if (q != parent) later[parent].insert(q);
  }
  return nonzeros;
}

// The coupling of the curvature terms at the smallest scale: each vertex's
// closed one-ring.
CouplingGraph SphereCoupling(int subdivisions) {
  const Mesh mesh = Icosphere(subdivisions, 1).mesh;
  const MeshTopology topology = BuildTopology(mesh);
  const RegionSet regions = BuildRegions(mesh, topology, 0);
  std::vector<int> offsets{0}, vertices;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    vertices.insert(vertices.end(), regions.dependencies_of(v),
                    regions.dependencies_of(v) + regions.num_dependencies(v));
    offsets.push_back(static_cast<int>(vertices.size()));
  }
  return BuildCouplingGraph(mesh.num_vertices(), offsets, vertices);
}

TEST(NestedDissection, IsAPermutationWithLessFillThanTheMeshOrder) {
  const CouplingGraph graph = SphereCoupling(3);  // 642 vertices
  const std::vector<int> position = NestedDissectionPositions(graph);
  std::vector<int> sorted = position;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(graph.num_vertices());
  std::iota(identity.begin(), identity.end(), 0);
  ASSERT_EQ(sorted, identity);
  const long nested = FactorNonzeros(graph, position);
  const long natural = FactorNonzeros(graph, identity);
  EXPECT_LT(nested, natural * 3 / 4) << nested << " against " << natural;
}

// In a postorder every subtree of the elimination tree occupies the
// positions just before its root.
bool Postordered(const CouplingGraph& graph, const std::vector<int>& position) {
  const int n = graph.num_vertices();
  std::vector<std::set<int>> later(n);  // by position
  for (int v = 0; v < n; ++v)
    for (int k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k)
      if (position[graph.neighbours[k]] > position[v])
        later[position[v]].insert(position[graph.neighbours[k]]);
  std::vector<int> parent(n, -1), first_descendant(n), subtree_size(n, 1);
  std::iota(first_descendant.begin(), first_descendant.end(), 0);
  for (int p = 0; p < n; ++p) {
    if (later[p].empty()) continue;
    parent[p] = *later[p].begin();
    for (int q : later[p])
      if (q != parent[p]) later[parent[p]].insert(q);
    first_descendant[parent[p]] =
        std::min(first_descendant[parent[p]], first_descendant[p]);
    subtree_size[parent[p]] += subtree_size[p];
  }
  for (int p = 0; p < n; ++p)
    if (p - first_descendant[p] + 1 != subtree_size[p]) return false;
  return true;
}

TEST(NestedDissection, IsPostordered) {
  // Edges 0-1 and 2-3 eliminated as 0, 2, 1, 3: vertex 2 sits inside the
  // subtree {0, 1}.
  const CouplingGraph chains = BuildCouplingGraph(4, {0, 2, 4}, {0, 1, 2, 3});
  EXPECT_FALSE(Postordered(chains, {0, 2, 1, 3}));
  EXPECT_TRUE(Postordered(chains, NestedDissectionPositions(chains)));
  const CouplingGraph sphere = SphereCoupling(2);
  EXPECT_TRUE(Postordered(sphere, NestedDissectionPositions(sphere)));
}

TEST(NestedDissection, HandlesGraphsWithoutEdges) {
  const CouplingGraph graph = BuildCouplingGraph(3, {0, 1, 2, 3}, {0, 1, 2});
  EXPECT_EQ(NestedDissectionPositions(graph), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(NestedDissectionPositions(CouplingGraph{}).empty());
}

}  // namespace
}  // namespace cdsp
