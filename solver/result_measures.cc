#include "cdsp/solver/result_measures.h"

#include <algorithm>
#include <cmath>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/mesh_topology.h"

namespace cdsp {

void CountBadFaces(const ShapeEnergy& energy, const Mesh& after, int* folded,
                   int* degenerate) {
  const MeshTopology& topology = energy.topology();
  const int faces = static_cast<int>(after.faces.size());
  std::vector<int> neighbours(faces, 0), against(faces, 0);
  for (std::size_t i = 0; i < topology.edges.size(); ++i) {
    const TopologyEdge& e = topology.edges[i];
    if (e.is_boundary()) continue;
    ++neighbours[e.face0];
    ++neighbours[e.face1];
    if (!(HingeAngle(after, e) <= energy.fold_limits()[i])) {
      ++against[e.face0];
      ++against[e.face1];
    }
  }
  *folded = *degenerate = 0;
  for (int f = 0; f < faces; ++f) {
    if (IsZeroAreaFace(after, f))
      ++*degenerate;
    else if (2 * against[f] > neighbours[f])
      ++*folded;
  }
}

void MeasureShape(const ShapeEnergy& energy, const Mesh& result,
                  const FreeVertices& free, const ShapeSanityMeter& meter,
                  ReconstructionReport& report) {
  const Mesh& mesh = energy.mesh();
  double angle_sum = 0;
  report.smallest_angle_degrees = mesh.faces.empty() ? 0 : 180;
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const auto& f = mesh.faces[i];
    bool sliver = false;
    for (int j = 0; j < 3; ++j) {
      const int a = f[j], b = f[(j + 1) % 3], c = f[(j + 2) % 3];
      const double after =
          CornerAngle(result.vertex(a), result.vertex(b), result.vertex(c));
      const double before =
          CornerAngle(mesh.vertex(a), mesh.vertex(b), mesh.vertex(c));
      const double change = std::abs(after - before) * kDegreesPerRadian;
      report.smallest_angle_degrees =
          std::min(report.smallest_angle_degrees, after * kDegreesPerRadian);
      sliver |= std::sin(after) < std::sin(energy.sliver_angles()[i][j]);
      angle_sum += change * change;
      report.angle_change_max_degrees =
          std::max(report.angle_change_max_degrees, change);
    }
    report.sliver_faces += sliver;
  }
  report.angle_change_rms_degrees =
      mesh.faces.empty() ? 0 : std::sqrt(angle_sum / (3 * mesh.faces.size()));
  double largest = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!energy.referenced()[v]) continue;
    largest = std::max(largest, (result.vertex(v) - mesh.vertex(v)).norm());
    report.fixed_vertices += !free.is_free[v];
    report.free_vertices += free.is_free[v];
  }
  report.max_displacement_relative =
      largest / UsedBoundingBox(mesh).diagonal().norm();
  const ShapeChange change = MeasureShapeChange(mesh, result.positions.data());
  report.max_shape_change_relative = change.max_relative;
  report.similarity_scale = change.scale;
  const ShapeSanity sanity = meter.Measure(result.positions.data());
  report.max_stretch_contrast = sanity.max_stretch_contrast;
  report.stretched_edges = sanity.stretched_edges;
  if (sanity.worst_edge >= 0) {
    const TopologyEdge& e = energy.topology().edges[sanity.worst_edge];
    report.worst_stretch_vertex =
        sanity.vertex_roughness[e.from] >= sanity.vertex_roughness[e.to]
            ? e.from
            : e.to;
  }
  report.max_displacement_roughness = sanity.max_roughness;
  report.rough_vertices = sanity.rough_vertices;
  report.worst_roughness_vertex = sanity.worst_vertex;
  report.new_creases = sanity.new_creases;
  report.new_crease_share = sanity.new_crease_share;
  report.max_bend_growth_degrees = sanity.max_bend_growth_degrees;
  report.worst_bend_vertex =
      sanity.worst_bend_edge >= 0
          ? energy.topology().edges[sanity.worst_bend_edge].from
          : -1;
  report.flagged_vertices = sanity.flagged_vertices;
}

}  // namespace cdsp
