// cdsp_check: what a user needs to know about a mesh before editing it.
//
//   cdsp_check --input=MESH [--triangulate] [--original=MESH]
//
// Prints counts, topology (boundary loops, components, genus), edge-length
// and triangle-quality figures, and every validation problem. Exits 0 only
// for a mesh that cdsp can process. With --original (the mesh a result was
// rebuilt from: same vertices and faces) it also prints the result's shape
// sanity against it (core/shape_sanity.h), as reports give it.
#include <gflags/gflags.h>

#include <cstdio>
#include <string>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_statistics.h"
#include "cdsp/io/mesh_validation.h"
#include "cli/program_support.h"

DEFINE_string(input, "", "Mesh to check (.obj, .off, .ply, .stl).");
DEFINE_bool(triangulate, false,
            "Split polygons into triangle fans instead of refusing them.");
DEFINE_string(original, "",
              "The mesh --input was rebuilt from (same vertices and faces): "
              "also print the shape sanity of --input against it.");

namespace cdsp {
namespace {

void PrintStatistics(const MeshStatistics& s) {
  std::printf("  vertices        %d (%d unreferenced)\n", s.vertices,
              s.unreferenced_vertices);
  std::printf("  faces           %d\n", s.faces);
  std::printf("  edges           %d\n", s.edges);
  std::printf("  boundary        %d edges in %d loops\n", s.boundary_edges,
              s.boundary_loops);
  std::printf("  components      %d\n", s.connected_components);
  std::printf("  Euler char.     %d\n", s.euler_characteristic);
  std::printf(
      "  bounding box    (%.6g, %.6g, %.6g) to (%.6g, %.6g, %.6g), "
      "diagonal %.6g\n",
      s.bounding_box_min.x(), s.bounding_box_min.y(), s.bounding_box_min.z(),
      s.bounding_box_max.x(), s.bounding_box_max.y(), s.bounding_box_max.z(),
      s.bounding_box_diagonal);
  std::printf("  edge length     min %.6g, mean %.6g, max %.6g\n",
              s.edge_length_min, s.edge_length_mean, s.edge_length_max);
  std::printf("  face area       total %.6g, min %.6g\n", s.total_area,
              s.face_area_min);
  std::printf("  min angle       %.3g deg (mean of per-face minima %.3g deg)\n",
              s.min_angle_degrees, s.mean_min_angle_degrees);
  std::printf("  aspect ratio    max %.4g, mean %.4g (1 = equilateral)\n",
              s.aspect_ratio_max, s.aspect_ratio_mean);
}

// Stretch contrast and displacement roughness of `mesh` against --original.
void PrintShapeSanity(const Mesh& mesh) {
  const Mesh original = ReadMesh(FLAGS_original);
  if (original.num_vertices() != mesh.num_vertices() ||
      original.faces != mesh.faces)
    throw InvalidInputError(FLAGS_original + ": other vertices or faces than " +
                            FLAGS_input +
                            "; --original must be the mesh it was rebuilt "
                            "from");
  const MeshTopology topology = BuildTopology(original);
  const ShapeSanity s = MeasureShapeSanity(original, mesh, topology);
  const TopologyEdge* worst =
      s.worst_edge < 0 ? nullptr : &topology.edges[s.worst_edge];
  std::printf("  against %s:\n", FLAGS_original.c_str());
  std::printf("  stretch contrast max %.4g (edge %d-%d), %d edges over %g\n",
              s.max_stretch_contrast, worst ? worst->from : -1,
              worst ? worst->to : -1, s.stretched_edges, kStretchContrastLimit);
  std::printf("  roughness        max %.4g (vertex %d), %d vertices over %g\n",
              s.max_roughness, s.worst_vertex, s.rough_vertices,
              kRoughnessLimit);
  const TopologyEdge* bent =
      s.worst_bend_edge < 0 ? nullptr : &topology.edges[s.worst_bend_edge];
  std::printf(
      "  new creases      %d (%.2f %% of the judged edges; bends grown "
      "past %g to over %g degrees), largest growth %.1f degrees (edge "
      "%d-%d)\n",
      s.new_creases, 100 * s.new_crease_share, kCreaseGrowthDegrees,
      kCreaseDegrees, s.max_bend_growth_degrees, bent ? bent->from : -1,
      bent ? bent->to : -1);
}

int Check() {
  if (FLAGS_input.empty()) {
    std::fprintf(stderr, "cdsp_check: error: --input=MESH is required\n");
    return program::kExitUsage;
  }
  ReadOptions options;
  options.triangulate = FLAGS_triangulate;
  options.validate = false;  // report every problem below instead
  const Mesh mesh = ReadMesh(FLAGS_input, options);
  const MeshValidation validation = ValidateMesh(mesh);

  std::printf("%s\n", FLAGS_input.c_str());
  bool indices_valid = true;
  for (const auto& p : validation.problems)
    if (p.kind == MeshProblemKind::kIndexOutOfRange) indices_valid = false;
  if (indices_valid) {
    const MeshStatistics stats = ComputeMeshStatistics(mesh);
    PrintStatistics(stats);
    if (validation.ok()) std::printf("  genus           %d\n", stats.genus);
  }
  int errors = 0;
  for (const auto& p : validation.problems) {
    std::printf("  %s: %s\n", p.is_error() ? "error" : "note",
                p.message.c_str());
    errors += p.is_error();
  }
  if (errors > 0) {
    std::printf("invalid: %d kind%s of error\n", errors, errors > 1 ? "s" : "");
    return program::kExitInvalidInput;
  }
  if (!FLAGS_original.empty()) PrintShapeSanity(mesh);
  std::printf("valid\n");
  return program::kExitOk;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  cdsp::program::ParseCommandLine(
      "Reports the counts, topology, quality and validation problems of a "
      "mesh.\nUsage: cdsp_check --input=MESH [--triangulate] [--original=MESH]",
      &argc, &argv);
  return cdsp::program::RunProgram("cdsp_check", [] {
    try {
      return cdsp::Check();
    } catch (const cdsp::InvalidMeshError& e) {
      // Faces that are not triangles: say how to go on.
      for (const auto& p : e.problems()) {
        if (p.kind == cdsp::MeshProblemKind::kNotATriangle) {
          throw cdsp::InvalidInputError(std::string(e.what()) +
                                        " (--triangulate splits them)");
        }
      }
      throw;
    }
  });
}
