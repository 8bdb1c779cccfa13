#include "cdsp/core/mesh_topology.h"

#include <string>

#include "cdsp/core/edge_incidence.h"
#include "cdsp/core/errors.h"

namespace cdsp {
namespace {

// Fills offsets/items so that items[offsets[v] .. offsets[v+1]) lists, for
// each v, the elements `add` reported for it, in element order.
template <typename ForEach>
void BuildRows(int rows, ForEach for_each, std::vector<int>& offsets,
               std::vector<int>& items) {
  offsets.assign(rows + 1, 0);
  for_each([&](int row, int) { ++offsets[row + 1]; });
  for (int r = 0; r < rows; ++r) offsets[r + 1] += offsets[r];
  items.resize(offsets[rows]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for_each([&](int row, int item) { items[fill[row]++] = item; });
}

}  // namespace

MeshTopology BuildTopology(const Mesh& mesh) {
  const int n = mesh.num_vertices();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.faces[f];
    for (int v : t) {
      if (v < 0 || v >= n) {
        throw InvalidInputError("BuildTopology: face " + std::to_string(f) +
                                " refers to vertex " + std::to_string(v) +
                                " of " + std::to_string(n));
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      throw InvalidInputError("BuildTopology: face " + std::to_string(f) +
                              " uses a vertex twice; see ValidateMesh");
    }
  }
  const EdgeIncidence incidence = BuildEdgeIncidence(mesh);
  MeshTopology topology;
  topology.num_vertices = n;
  topology.faces = mesh.faces;
  topology.edges.reserve(incidence.num_edges());
  for (int e = 0; e < incidence.num_edges(); ++e) {
    const int uses = incidence.num_uses(e);
    const auto [a, b] = incidence.edges[e];
    const std::string name =
        "edge " + std::to_string(a) + "-" + std::to_string(b);
    if (uses > 2) {
      throw InvalidInputError("BuildTopology: " + name + " has " +
                              std::to_string(uses) +
                              " faces (non-manifold); see ValidateMesh");
    }
    if (uses == 2 &&
        incidence.use(e, 0).forward == incidence.use(e, 1).forward) {
      throw InvalidInputError("BuildTopology: the faces of " + name +
                              " are inconsistently oriented; see ValidateMesh");
    }
    const EdgeUse& first = incidence.use(e, 0);
    const auto& f0 = mesh.faces[first.face];
    TopologyEdge edge;
    edge.from = f0[first.corner];
    edge.to = f0[(first.corner + 1) % 3];
    edge.face0 = first.face;
    edge.opposite0 = f0[(first.corner + 2) % 3];
    edge.face1 = -1;
    edge.opposite1 = -1;
    if (uses == 2) {
      const EdgeUse& second = incidence.use(e, 1);
      edge.face1 = second.face;
      edge.opposite1 = mesh.faces[second.face][(second.corner + 2) % 3];
    }
    topology.edges.push_back(edge);
  }

  BuildRows(
      n,
      [&](auto add) {
        for (int f = 0; f < mesh.num_faces(); ++f)
          for (int v : mesh.faces[f]) add(v, f);
      },
      topology.vertex_face_offsets, topology.vertex_faces);
  BuildRows(
      n,
      [&](auto add) {
        for (int e = 0; e < topology.num_edges(); ++e) {
          add(topology.edges[e].from, e);
          add(topology.edges[e].to, e);
        }
      },
      topology.vertex_edge_offsets, topology.vertex_edges);
  topology.boundary_vertex.assign(n, false);
  for (const TopologyEdge& edge : topology.edges) {
    if (edge.is_boundary())
      topology.boundary_vertex[edge.from] = topology.boundary_vertex[edge.to] =
          true;
  }
  return topology;
}

}  // namespace cdsp
