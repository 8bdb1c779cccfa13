#include "cdsp/core/shape_sanity.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>

#include "cdsp/core/mesh_geometry.h"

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

void MeasureContrast(const std::vector<double>& contrasts,
                     const MeshTopology& topology, ShapeSanity& sanity) {
  for (int e = 0; e < topology.num_edges(); ++e) {
    const double contrast = contrasts[e];
    if (std::isnan(contrast)) continue;
    const TopologyEdge& edge = topology.edges[e];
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

// The weights c_u of the least-squares affine fit of values over the
// `ring` vertices, evaluated at vertex v: fit(v) = Σ c_u d_u. Directions the
// ring does not span (a flat ring's normal) get no slope. With P the ring's
// centred offsets from v, P̄ their mean, the fit at v is mean(d) − P̄ P⁺ d,
// P⁺ the pseudo-inverse (P⁺ 1 = 0 as P's columns sum to zero).
std::vector<double> AffineFitWeights(const Mesh& input,
                                     const std::vector<int>& ring, int v) {
  const int n = static_cast<int>(ring.size());
  Eigen::MatrixXd offsets(n, 3);
  for (int k = 0; k < n; ++k)
    offsets.row(k) = (input.vertex(ring[k]) - input.vertex(v)).transpose();
  const Eigen::RowVector3d offset_mean = offsets.colwise().mean();
  offsets.rowwise() -= offset_mean;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(offsets);
  solver.setThreshold(1e-6);
  const Eigen::RowVectorXd slope_part =
      offset_mean * solver.pseudoInverse();  // 1 × n
  std::vector<double> weights(n);
  for (int k = 0; k < n; ++k) weights[k] = 1.0 / n - slope_part[k];
  return weights;
}

}  // namespace

ShapeSanityMeter::ShapeSanityMeter(const Mesh& input,
                                   const MeshTopology& topology)
    : input_(input),
      topology_(topology),
      mean_lengths_(MeanEdgeLengths(input, topology)) {
  // L_e: the input length, or half the endpoints' mean where that is longer.
  for (const TopologyEdge& e : topology.edges)
    lengths_.push_back(
        std::max(EdgeLength(input, e),
                 0.25 * (mean_lengths_[e.from] + mean_lengths_[e.to])));
  const std::vector<std::array<int, 3>> face_edges = FaceEdges(topology);
  std::vector<int> mark(topology.num_vertices, 0), ring;
  ring_offsets_.push_back(0);
  fit_offsets_.push_back(0);
  for (int v = 0; v < topology.num_vertices; ++v) {
    // The edges of v's faces: its spokes, then its one-ring's rim.
    for (int k = topology.vertex_edge_offsets[v];
         k < topology.vertex_edge_offsets[v + 1]; ++k)
      ring_edges_.push_back(topology.vertex_edges[k]);
    for (int k = topology.vertex_face_offsets[v];
         k < topology.vertex_face_offsets[v + 1]; ++k)
      for (int e : face_edges[topology.vertex_faces[k]])
        if (e >= 0 && topology.edges[e].from != v && topology.edges[e].to != v)
          ring_edges_.push_back(e);
    ring_offsets_.push_back(static_cast<int>(ring_edges_.size()));
    if (topology.vertex_edge_offsets[v] < topology.vertex_edge_offsets[v + 1]) {
      ThreeRing(topology, v, mark, ring);
      const std::vector<double> weights = AffineFitWeights(input, ring, v);
      fit_vertices_.insert(fit_vertices_.end(), ring.begin(), ring.end());
      fit_weights_.insert(fit_weights_.end(), weights.begin(), weights.end());
    }
    fit_offsets_.push_back(static_cast<int>(fit_vertices_.size()));
  }
  for (int e = 0; e < topology.num_edges(); ++e) {
    const TopologyEdge& edge = topology.edges[e];
    input_bends_.push_back(Bend(input.positions.data(), e));
    judged_.push_back(JudgedForCreases(input, edge));
  }
}

bool JudgedForCreases(const Mesh& input, const TopologyEdge& edge) {
  return !edge.is_boundary() &&
         SmallestCornerDegrees(input, edge.face0) >= kCreaseJudgedAngleDegrees &&
         SmallestCornerDegrees(input, edge.face1) >= kCreaseJudgedAngleDegrees;
}

double ShapeSanityMeter::Bend(const double* positions, int e) const {
  const TopologyEdge& edge = topology_.edges[e];
  if (edge.is_boundary()) return 0;
  auto normal = [&](int f) {
    const auto& c = input_.faces[f];
    const Eigen::Map<const Eigen::Vector3d> a(positions + 3 * c[0]),
        b(positions + 3 * c[1]), d(positions + 3 * c[2]);
    return Eigen::Vector3d((b - a).cross(d - a));
  };
  return AngleBetween(normal(edge.face0), normal(edge.face1)) *
         kDegreesPerRadian;
}

std::vector<char> ShapeSanityMeter::MeasureCreases(
    const double* positions, ShapeSanity& sanity) const {
  int judged = 0;
  std::vector<char> creased(topology_.num_vertices, 0);
  for (int e = 0; e < topology_.num_edges(); ++e) {
    const TopologyEdge& edge = topology_.edges[e];
    if (!judged_[e]) continue;
    ++judged;
    const double bend = Bend(positions, e);
    const double growth = bend - input_bends_[e];
    if (growth > sanity.max_bend_growth_degrees) {
      sanity.max_bend_growth_degrees = growth;
      sanity.worst_bend_edge = e;
    }
    if (growth > kCreaseGrowthDegrees && bend > kCreaseDegrees) {
      ++sanity.new_creases;
      creased[edge.from] = creased[edge.to] = 1;
    }
  }
  sanity.new_crease_share =
      judged > 0 ? static_cast<double>(sanity.new_creases) / judged : 0;
  return creased;
}

std::vector<double> ShapeSanityMeter::Contrasts(const double* positions) const {
  const int edges = topology_.num_edges();
  std::vector<double> log_r(edges);
  for (int e = 0; e < edges; ++e) {
    const TopologyEdge& edge = topology_.edges[e];
    const Eigen::Map<const Eigen::Vector3d> a(positions + 3 * edge.from);
    const Eigen::Map<const Eigen::Vector3d> b(positions + 3 * edge.to);
    log_r[e] =
        lengths_[e] > 0 ? std::log((b - a).norm() / lengths_[e]) : std::nan("");
  }
  // log m_v: the mean log stretch over the edges of v's faces.
  std::vector<double> log_m(topology_.num_vertices, 0);
  for (int v = 0; v < topology_.num_vertices; ++v) {
    double sum = 0;
    int count = 0;
    for (int k = ring_offsets_[v]; k < ring_offsets_[v + 1]; ++k)
      if (!std::isnan(log_r[ring_edges_[k]]))
        sum += log_r[ring_edges_[k]], ++count;
    log_m[v] = count > 0 ? sum / count : 0;
  }
  std::vector<double> contrasts(edges, std::nan(""));
  for (int e = 0; e < edges; ++e) {
    const TopologyEdge& edge = topology_.edges[e];
    if (!std::isnan(log_r[e]))
      contrasts[e] =
          std::exp(log_r[e] - std::min(log_m[edge.from], log_m[edge.to]));
  }
  return contrasts;
}

double ShapeSanityMeter::Roughness(const double* positions, int v) const {
  const int first = fit_offsets_[v], last = fit_offsets_[v + 1];
  if (first == last || !(mean_lengths_[v] > 0)) return 0;
  auto move = [&](int u) {
    return Eigen::Map<const Eigen::Vector3d>(positions + 3 * u) -
           input_.vertex(u);
  };
  Eigen::Vector3d fit = Eigen::Vector3d::Zero();
  for (int k = first; k < last; ++k)
    fit += fit_weights_[k] * move(fit_vertices_[k]);
  return (move(v) - fit).norm() / mean_lengths_[v];
}

ShapeSanity ShapeSanityMeter::Measure(const double* positions) const {
  ShapeSanity sanity;
  const int n = topology_.num_vertices;
  sanity.vertex_contrast.assign(n, 0);
  sanity.vertex_roughness.assign(n, 0);
  MeasureContrast(Contrasts(positions), topology_, sanity);
  for (int v = 0; v < n; ++v) {
    const double roughness = Roughness(positions, v);
    sanity.vertex_roughness[v] = roughness;
    sanity.rough_vertices += roughness > kRoughnessLimit;
    if (roughness > sanity.max_roughness) {
      sanity.max_roughness = roughness;
      sanity.worst_vertex = v;
    }
  }
  const std::vector<char> creased = MeasureCreases(positions, sanity);
  for (int v = 0; v < n; ++v)
    if (sanity.vertex_contrast[v] > kStretchContrastLimit ||
        sanity.vertex_roughness[v] > kRoughnessLimit || creased[v])
      sanity.flagged_vertices.push_back(v);
  return sanity;
}

double ShapeSanityMeter::Worst(const double* positions) const {
  double worst = 1;
  for (double c : Contrasts(positions))
    if (c > worst) worst = c;  // NaN compares false
  for (int v = 0; v < topology_.num_vertices; ++v)
    worst = std::max(worst, Roughness(positions, v));
  return worst;
}

ShapeChange MeasureShapeChange(const Mesh& input, const double* positions) {
  std::vector<char> used(input.num_vertices(), 0);
  for (const auto& face : input.faces)
    for (int v : face) used[v] = 1;
  const int count = static_cast<int>(std::count(used.begin(), used.end(), 1));
  ShapeChange change;
  if (count < 3) return change;
  Eigen::Matrix3Xd from(3, count), to(3, count);
  for (int v = 0, k = 0; v < input.num_vertices(); ++v) {
    if (!used[v]) continue;
    from.col(k) = input.vertex(v);
    to.col(k++) = Eigen::Vector3d::Map(positions + 3 * v);
  }
  const Eigen::Matrix4d similarity = Eigen::umeyama(from, to, true);
  change.scale = similarity.block<3, 1>(0, 0).norm();
  const double diagonal = UsedBoundingBox(input).diagonal().norm();
  if (!(change.scale > 0) || !(diagonal > 0)) return change;
  const Eigen::Matrix3Xd placed =
      (similarity.block<3, 3>(0, 0) * from).colwise() +
      similarity.block<3, 1>(0, 3);
  change.max_relative =
      (placed - to).colwise().norm().maxCoeff() / change.scale / diagonal;
  return change;
}

ShapeSanity MeasureShapeSanity(const Mesh& input, const Mesh& result,
                               const MeshTopology& topology) {
  return ShapeSanityMeter(input, topology).Measure(result.positions.data());
}

}  // namespace cdsp
