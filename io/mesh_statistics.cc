#include "cdsp/io/mesh_statistics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/disjoint_sets.h"
#include "cdsp/core/edge_incidence.h"
#include "cdsp/core/mesh_geometry.h"

namespace cdsp {

namespace {

// Edges, boundary loops, components, Euler characteristic and genus.
void MeasureTopology(const Mesh& mesh, const EdgeIncidence& incidence,
                     const std::vector<bool>& referenced, int referenced_count,
                     MeshStatistics& stats) {
  internal::DisjointSets components(stats.vertices);
  internal::DisjointSets boundary(stats.vertices);
  std::vector<bool> on_boundary(stats.vertices, false);
  double length_sum = 0;
  stats.edge_length_min = std::numeric_limits<double>::infinity();
  for (int e = 0; e < incidence.num_edges(); ++e) {
    const auto [a, b] = incidence.edges[e];
    components.Union(a, b);
    if (incidence.num_uses(e) == 1) {
      ++stats.boundary_edges;
      boundary.Union(a, b);
      on_boundary[a] = on_boundary[b] = true;
    }
    const double length = (mesh.vertex(a) - mesh.vertex(b)).norm();
    length_sum += length;
    stats.edge_length_min = std::min(stats.edge_length_min, length);
    stats.edge_length_max = std::max(stats.edge_length_max, length);
  }
  if (stats.edges > 0) {
    stats.edge_length_mean = length_sum / stats.edges;
  } else {
    stats.edge_length_min = 0;
  }
  for (int v = 0; v < stats.vertices; ++v) {
    if (referenced[v] && components.Find(v) == v) ++stats.connected_components;
    if (on_boundary[v] && boundary.Find(v) == v) ++stats.boundary_loops;
  }
  stats.euler_characteristic = referenced_count - stats.edges + stats.faces;
  stats.genus = (2 * stats.connected_components - stats.boundary_loops -
                 stats.euler_characteristic) /
                2;
}

// Areas, smallest angles and aspect ratios of the faces with three distinct
// corners.
void MeasureFaces(const Mesh& mesh, MeshStatistics& stats) {
  int measured = 0;
  double min_angle_sum = 0, aspect_sum = 0;
  stats.face_area_min = std::numeric_limits<double>::infinity();
  stats.min_angle_degrees = 180;
  for (const auto& face : mesh.faces) {
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0])
      continue;
    const Eigen::Vector3d p[3] = {mesh.vertex(face[0]), mesh.vertex(face[1]),
                                  mesh.vertex(face[2])};
    const double area = TriangleArea(p[0], p[1], p[2]);
    stats.total_area += area;
    stats.face_area_min = std::min(stats.face_area_min, area);
    double smallest = 180, lengths[3];
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d u = p[(c + 1) % 3] - p[c],
                            w = p[(c + 2) % 3] - p[c];
      smallest = std::min(smallest, AngleBetween(u, w) * kDegreesPerRadian);
      lengths[c] = u.norm();
    }
    // R = abc / (4A), r = 2A / (a + b + c).
    const double product = lengths[0] * lengths[1] * lengths[2];
    const double perimeter = lengths[0] + lengths[1] + lengths[2];
    const double aspect = area > 0 ? product * perimeter / (16 * area * area)
                                   : std::numeric_limits<double>::infinity();
    stats.min_angle_degrees = std::min(stats.min_angle_degrees, smallest);
    stats.aspect_ratio_max = std::max(stats.aspect_ratio_max, aspect);
    min_angle_sum += smallest;
    aspect_sum += aspect;
    ++measured;
  }
  if (measured > 0) {
    stats.mean_min_angle_degrees = min_angle_sum / measured;
    stats.aspect_ratio_mean = aspect_sum / measured;
  } else {
    stats.face_area_min = 0;
    stats.min_angle_degrees = 0;
  }
}

}  // namespace

MeshStatistics ComputeMeshStatistics(const Mesh& mesh) {
  MeshStatistics stats;
  stats.vertices = mesh.num_vertices();
  stats.faces = mesh.num_faces();
  const EdgeIncidence incidence = BuildEdgeIncidence(mesh);
  stats.edges = incidence.num_edges();
  std::vector<bool> referenced(stats.vertices, false);
  for (const auto& face : mesh.faces)
    for (int v : face) referenced[v] = true;
  int referenced_count = 0;
  for (int v = 0; v < stats.vertices; ++v) referenced_count += referenced[v];
  stats.unreferenced_vertices = stats.vertices - referenced_count;
  const Eigen::AlignedBox3d box = UsedBoundingBox(mesh);
  if (!box.isEmpty()) {
    stats.bounding_box_min = box.min();
    stats.bounding_box_max = box.max();
    stats.bounding_box_diagonal = box.diagonal().norm();
  }
  MeasureTopology(mesh, incidence, referenced, referenced_count, stats);
  MeasureFaces(mesh, stats);
  return stats;
}

}  // namespace cdsp
