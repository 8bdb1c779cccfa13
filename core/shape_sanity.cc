#include "cdsp/core/shape_sanity.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace cdsp {
namespace {

double EdgeLength(const Mesh& mesh, const TopologyEdge& e) {
  return (mesh.vertex(e.to) - mesh.vertex(e.from)).norm();
}

// The mean input length of each vertex's edges (0 for unreferenced ones).
std::vector<double> MeanEdgeLengths(const Mesh& input,
                                    const MeshTopology& topology) {
  std::vector<double> mean(topology.num_vertices, 0);
  for (int v = 0; v < topology.num_vertices; ++v) {
    const int first = topology.vertex_edge_offsets[v];
    const int last = topology.vertex_edge_offsets[v + 1];
    for (int k = first; k < last; ++k)
      mean[v] += EdgeLength(input, topology.edges[topology.vertex_edges[k]]);
    if (last > first) mean[v] /= last - first;
  }
  return mean;
}

// log(r_e) per edge, against the larger of the edge's input length and half
// its endpoints' mean edge length: a sliver's short edge that opens up to
// an ordinary length makes a better triangle, not a spike. NaN where that
// length is zero.
std::vector<double> LogStretch(const Mesh& input, const Mesh& result,
                               const MeshTopology& topology,
                               const std::vector<double>& mean_lengths) {
  std::vector<double> log_r(topology.edges.size());
  for (std::size_t i = 0; i < topology.edges.size(); ++i) {
    const TopologyEdge& e = topology.edges[i];
    const double before =
        std::max(EdgeLength(input, e),
                 0.25 * (mean_lengths[e.from] + mean_lengths[e.to]));
    const double after = EdgeLength(result, e);
    log_r[i] = before > 0 ? std::log(after / before) : std::nan("");
  }
  return log_r;
}

// The three edges of each face, from the edges' face records.
std::vector<std::array<int, 3>> FaceEdges(const MeshTopology& topology) {
  std::vector<std::array<int, 3>> face_edges(topology.faces.size(),
                                             {-1, -1, -1});
  std::vector<int> filled(topology.faces.size(), 0);
  for (int e = 0; e < topology.num_edges(); ++e)
    for (int f : {topology.edges[e].face0, topology.edges[e].face1})
      if (f >= 0) face_edges[f][filled[f]++] = e;
  return face_edges;
}

// log(m_v): the mean log stretch over the edges of v's faces, each once.
std::vector<double> LogOneRingStretch(const MeshTopology& topology,
                                      const std::vector<double>& log_r) {
  const std::vector<std::array<int, 3>> face_edges = FaceEdges(topology);
  std::vector<double> log_m(topology.num_vertices, 0);
  for (int v = 0; v < topology.num_vertices; ++v) {
    double sum = 0;
    int count = 0;
    auto add = [&](int e) {
      if (e >= 0 && !std::isnan(log_r[e])) sum += log_r[e], ++count;
    };
    for (int k = topology.vertex_edge_offsets[v];
         k < topology.vertex_edge_offsets[v + 1]; ++k)
      add(topology.vertex_edges[k]);
    for (int k = topology.vertex_face_offsets[v];
         k < topology.vertex_face_offsets[v + 1]; ++k)
      for (int e : face_edges[topology.vertex_faces[k]])
        if (e >= 0 && topology.edges[e].from != v && topology.edges[e].to != v)
          add(e);  // the rim
    log_m[v] = count > 0 ? sum / count : 0;
  }
  return log_m;
}

void MeasureContrast(const Mesh& input, const Mesh& result,
                     const MeshTopology& topology,
                     const std::vector<double>& mean_lengths,
                     ShapeSanity& sanity) {
  const std::vector<double> log_r =
      LogStretch(input, result, topology, mean_lengths);
  const std::vector<double> log_m = LogOneRingStretch(topology, log_r);
  for (int e = 0; e < topology.num_edges(); ++e) {
    if (std::isnan(log_r[e])) continue;
    const TopologyEdge& edge = topology.edges[e];
    const double contrast =
        std::exp(log_r[e] - std::min(log_m[edge.from], log_m[edge.to]));
    for (int v : {edge.from, edge.to})
      sanity.vertex_contrast[v] = std::max(sanity.vertex_contrast[v], contrast);
    sanity.stretched_edges += contrast > kStretchContrastLimit;
    if (contrast > sanity.max_stretch_contrast) {
      sanity.max_stretch_contrast = contrast;
      sanity.worst_edge = e;
    }
  }
}

// The vertices within three edges of v, v excluded, into `ring` (`mark`
// holds v + 1 for those already in it).
void ThreeRing(const MeshTopology& topology, int v, std::vector<int>& mark,
               std::vector<int>& ring) {
  ring.clear();
  mark[v] = v + 1;
  std::size_t begin = 0;
  ring.push_back(v);
  for (int depth = 0; depth < 3; ++depth) {
    const std::size_t end = ring.size();
    for (std::size_t i = begin; i < end; ++i)
      for (int k = topology.vertex_edge_offsets[ring[i]];
           k < topology.vertex_edge_offsets[ring[i] + 1]; ++k) {
        const int u = topology.Neighbor(topology.vertex_edges[k], ring[i]);
        if (mark[u] != v + 1) mark[u] = v + 1, ring.push_back(u);
      }
    begin = end;
  }
  ring.erase(ring.begin());
}

void MeasureRoughness(const Mesh& input, const Mesh& result,
                      const MeshTopology& topology,
                      const std::vector<double>& mean_lengths,
                      ShapeSanity& sanity) {
  std::vector<int> mark(topology.num_vertices, 0), ring;
  for (int v = 0; v < topology.num_vertices; ++v) {
    if (topology.vertex_edge_offsets[v] == topology.vertex_edge_offsets[v + 1])
      continue;  // unreferenced
    const double length = mean_lengths[v];
    ThreeRing(topology, v, mark, ring);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int u : ring) mean += result.vertex(u) - input.vertex(u);
    mean /= static_cast<double>(ring.size());
    const double roughness =
        length > 0 ? (result.vertex(v) - input.vertex(v) - mean).norm() / length
                   : 0;
    sanity.vertex_roughness[v] = roughness;
    sanity.rough_vertices += roughness > kRoughnessLimit;
    if (roughness > sanity.max_roughness) {
      sanity.max_roughness = roughness;
      sanity.worst_vertex = v;
    }
  }
}

}  // namespace

ShapeSanity MeasureShapeSanity(const Mesh& input, const Mesh& result,
                               const MeshTopology& topology) {
  ShapeSanity sanity;
  sanity.vertex_contrast.assign(topology.num_vertices, 0);
  sanity.vertex_roughness.assign(topology.num_vertices, 0);
  const std::vector<double> mean_lengths = MeanEdgeLengths(input, topology);
  MeasureContrast(input, result, topology, mean_lengths, sanity);
  MeasureRoughness(input, result, topology, mean_lengths, sanity);
  for (int v = 0; v < topology.num_vertices; ++v)
    if (sanity.vertex_contrast[v] > kStretchContrastLimit ||
        sanity.vertex_roughness[v] > kRoughnessLimit)
      sanity.flagged_vertices.push_back(v);
  return sanity;
}

}  // namespace cdsp
