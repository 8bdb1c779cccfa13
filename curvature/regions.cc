#include "curvature/regions.h"

#include <algorithm>

namespace cdsp {

RegionSet BuildRegions(const Mesh& reference, const MeshTopology& topology,
                       double radius) {
  const int n = topology.num_vertices;
  RegionSet regions;
  regions.radius = radius;
  regions.edge_offsets.reserve(n + 1);
  regions.face_offsets.reserve(n + 1);
  regions.dependency_offsets.reserve(n + 1);
  regions.member_offsets.reserve(n + 1);
  regions.edge_offsets.push_back(0);
  regions.face_offsets.push_back(0);
  regions.dependency_offsets.push_back(0);
  regions.member_offsets.push_back(0);

  // Scratch marks, reset after each region so that the work per region is
  // proportional to its size.
  std::vector<int> face_hits(reference.num_faces(), 0);
  std::vector<int> edge_hits(topology.num_edges(), 0);
  std::vector<char> is_member(n, 0), is_dependency(n, 0);
  std::vector<int> members, touched_faces, touched_edges, dependencies;
  const double radius2 = radius * radius;

  for (int v = 0; v < n; ++v) {
    // Breadth-first through vertices within the radius.
    members.assign(1, v);
    is_member[v] = 1;
    for (std::size_t head = 0; head < members.size(); ++head) {
      const int u = members[head];
      for (int k = topology.vertex_edge_offsets[u]; k < topology.vertex_edge_offsets[u + 1]; ++k) {
        const int w = topology.Neighbor(topology.vertex_edges[k], u);
        if (is_member[w] || (reference.vertex(w) - reference.vertex(v)).squaredNorm() > radius2)
          continue;
        is_member[w] = 1;
        members.push_back(w);
      }
    }
    touched_faces.clear();
    touched_edges.clear();
    dependencies.clear();
    for (int u : members) {
      for (int k = topology.vertex_face_offsets[u]; k < topology.vertex_face_offsets[u + 1]; ++k) {
        const int f = topology.vertex_faces[k];
        if (face_hits[f]++ == 0) touched_faces.push_back(f);
      }
      for (int k = topology.vertex_edge_offsets[u]; k < topology.vertex_edge_offsets[u + 1]; ++k) {
        const int e = topology.vertex_edges[k];
        if (edge_hits[e]++ == 0) touched_edges.push_back(e);
      }
    }
    std::sort(touched_faces.begin(), touched_faces.end());
    std::sort(touched_edges.begin(), touched_edges.end());
    for (int f : touched_faces) {
      regions.faces.push_back({f, face_hits[f]});
      face_hits[f] = 0;
      for (int w : topology.faces[f]) {
        if (!is_dependency[w]) {
          is_dependency[w] = 1;
          dependencies.push_back(w);
        }
      }
    }
    for (int e : touched_edges) {
      if (!topology.edges[e].is_boundary()) regions.edges.push_back({e, edge_hits[e]});
      edge_hits[e] = 0;
    }
    std::sort(dependencies.begin(), dependencies.end());
    for (int w : dependencies) is_dependency[w] = 0;
    regions.dependencies.insert(regions.dependencies.end(), dependencies.begin(), dependencies.end());
    std::sort(members.begin(), members.end());
    for (int u : members) is_member[u] = 0;
    if (touched_faces.empty()) members.clear();  // an unreferenced vertex has no cell
    regions.members.insert(regions.members.end(), members.begin(), members.end());

    regions.edge_offsets.push_back(static_cast<int>(regions.edges.size()));
    regions.face_offsets.push_back(static_cast<int>(regions.faces.size()));
    regions.dependency_offsets.push_back(static_cast<int>(regions.dependencies.size()));
    regions.member_offsets.push_back(static_cast<int>(regions.members.size()));
  }
  return regions;
}

double AverageOneRingRadius(const Mesh& mesh, const MeshTopology& topology) {
  double sum = 0;
  int counted = 0;
  for (int v = 0; v < topology.num_vertices; ++v) {
    const int begin = topology.vertex_edge_offsets[v];
    const int end = topology.vertex_edge_offsets[v + 1];
    if (begin == end) continue;
    double ring = 0;
    for (int k = begin; k < end; ++k)
      ring += (mesh.vertex(topology.Neighbor(topology.vertex_edges[k], v)) - mesh.vertex(v)).norm();
    sum += ring / (end - begin);
    ++counted;
  }
  return counted > 0 ? sum / counted : 0;
}

}  // namespace cdsp
