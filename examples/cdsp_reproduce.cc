// cdsp_reproduce: the paper's experiments, side by side with its σ values.
//
//   cdsp_reproduce --out=DIR [--only=NAME,...] [--reduced] [--list] [solver flags]
//
// Each experiment edits a mesh's curvatures, rebuilds the surface and
// measures σ with the library's score on the result. For each it writes the
// result mesh, before and after renders (same view) and the mean-curvature
// plots original / target / achieved; DIR/summary.json collects σ (ours and
// the paper's), the parameters and the times, and a table is printed.
// --reduced runs every experiment on a small mesh with few iterations (the
// test of this program); docs/reproduction.md shows a full run.
#include <gflags/gflags.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "curvature/curvature_field.h"
#include "curvature/mesh_topology.h"
#include "curvature/regions.h"
#include "examples/edit_description.h"
#include "examples/program_support.h"
#include "examples/solver_flags.h"
#include "io/curvature_plots.h"
#include "io/file_access.h"
#include "io/image.h"
#include "io/json_writer.h"
#include "io/mesh_io.h"
#include "io/mesh_render.h"
#include "io/mesh_statistics.h"
#include "solver/reconstruction.h"

DEFINE_string(out, "", "Folder for the results (must exist).");
DEFINE_string(only, "", "Run only these experiments (comma-separated names; see --list).");
DEFINE_bool(reduced, false, "Small meshes and few iterations: checks that every experiment runs.");
DEFINE_bool(list, false, "List the experiments and exit.");
DEFINE_string(cgal_meshes, CDSP_CGAL_MESH_DIR, "Folder of the libcgal-demo meshes.");
DEFINE_string(shared_meshes, CDSP_SHARED_MESH_DIR, "Folder of the shared test meshes.");

namespace cdsp {
namespace {

constexpr double kNoPaperValue = std::numeric_limits<double>::quiet_NaN();

enum class Fixing { kNone, kLowest5Percent, kBoundary };

struct Experiment {
  std::string name;
  std::string figure;       // where the paper shows it
  std::string description;  // the edit, as the paper writes it
  double paper_sigma;
  std::string mesh, reduced_mesh;  // paths under the mesh folders
  Fixing fixing;
  // Builds the edit once the mesh is known (constants scale with its size).
  std::function<program::EditDescription(const Mesh& mesh, double size)> edit;
};

program::EditDescription Op(const std::string& op, Which which = Which::kBoth) {
  program::EditDescription e;
  e.op = op;
  e.which = which;
  return e;
}

// The paper gives constants for its models; ours are scaled by 1 / size,
// size the half-diagonal of the mesh's bounding box (a unit sphere: √3).
std::vector<Experiment> Experiments() {
  const std::string blob = "cgal:blobby.off", bunny = "cgal:bunny00.off", small_bunny = "shared:bunny_3k.off";
  auto scale = [](double factor, Which which) {
    return [=](const Mesh&, double) {
      program::EditDescription e = Op("scale", which);
      e.factor = factor;
      return e;
    };
  };
  auto set = [](double value, Which which) {
    return [=](const Mesh&, double size) {
      program::EditDescription e = Op("set", which);
      e.value = value / size;
      return e;
    };
  };
  return {
      {"fig2_k1_double", "Figure 2, Table 1", "κ1 → 2κ1", 0.950, blob, blob, Fixing::kLowest5Percent,
       scale(2, Which::kK1)},
      {"fig2_k1_constant", "Figure 2, Table 1", "κ1 → 2 (2 / size here)", 0.944, blob, blob,
       Fixing::kLowest5Percent, set(2, Which::kK1)},
      {"fig2_k2_zero", "Figure 2, Table 1", "κ2 → 0", 0.858, blob, blob, Fixing::kLowest5Percent,
       [](const Mesh&, double) {
         program::EditDescription e = Op("set", Which::kK2);
         e.value = 0;
         return e;
       }},
      {"fig2_both_constant", "Figure 2, Table 1", "κ1,2 → 1.5 (1.5 / size here)", 0.999, blob, blob,
       Fixing::kLowest5Percent, set(1.5, Which::kBoth)},
      {"fig2_k2_negate", "Figure 2, Table 1", "κ2 → −κ2", 0.988, blob, blob, Fixing::kLowest5Percent,
       [](const Mesh&, double) { return Op("negate", Which::kK2); }},
      {"fig2_cross_scale", "Figure 2, Table 1", "κ1,2 → κ'1,2 (4 one-ring radii)", 0.994, blob, blob,
       Fixing::kLowest5Percent, [](const Mesh&, double) { return Op("cross_scale"); }},
      {"fig5_clamp", "Figure 5, Table 1", "clamp κ1,2 to [p5 κ2, p95 κ1]", 0.821, bunny, small_bunny,
       Fixing::kLowest5Percent, [](const Mesh&, double) { return Op("clamp"); }},
      {"fig5_cross_scale", "Figure 5, Table 1", "cross-scale smoothing (4 one-ring radii)", 0.963, bunny, small_bunny,
       Fixing::kLowest5Percent, [](const Mesh&, double) { return Op("cross_scale"); }},
      {"fig5_enhance", "Figure 5, Table 1", "feature enhancement (λ 0.5)", 0.721, bunny, small_bunny,
       Fixing::kLowest5Percent, [](const Mesh&, double) { return Op("enhance"); }},
  };
}

std::string MeshPath(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string folder = spec.substr(0, colon) == "cgal" ? FLAGS_cgal_meshes : FLAGS_shared_meshes;
  return folder + "/" + spec.substr(colon + 1);
}

std::vector<bool> Fixed(const Mesh& mesh, const MeshTopology& topology, Fixing fixing) {
  std::vector<bool> fixed(mesh.num_vertices(), false);
  if (fixing == Fixing::kBoundary) {
    for (int v = 0; v < mesh.num_vertices(); ++v) fixed[v] = topology.boundary_vertex[v];
  } else if (fixing == Fixing::kLowest5Percent) {
    std::vector<double> heights;
    for (int v = 0; v < mesh.num_vertices(); ++v) heights.push_back(mesh.positions[3 * v + 1]);
    const double below = Percentile(heights, 5);
    for (int v = 0; v < mesh.num_vertices(); ++v) fixed[v] = mesh.positions[3 * v + 1] <= below;
  }
  return fixed;
}

std::vector<double> MeanCurvature(const std::vector<double>& k1, const std::vector<double>& k2) {
  std::vector<double> h(k1.size());
  for (std::size_t v = 0; v < h.size(); ++v) h[v] = 0.5 * (k1[v] + k2[v]);
  return h;
}

struct Outcome {
  double sigma = 0, seconds = 0, angle_rms = 0, smallest_angle = 0;
  int lm_iterations = 0, rejected_steps = 0, flipped = 0, degenerate = 0, vertices = 0;
  std::string mesh;
};

Outcome Run(const Experiment& x, std::vector<FileContent>& files) {
  const std::string path = MeshPath(FLAGS_reduced ? x.reduced_mesh : x.mesh);
  const Mesh mesh = ReadMesh(path);
  const MeshTopology topology = BuildTopology(mesh);
  const double one_ring = AverageOneRingRadius(mesh, topology);
  const double size = 0.5 * ComputeMeshStatistics(mesh).bounding_box_diagonal;
  const CurvatureField before = ComputeCurvatureField(mesh, topology, BuildRegions(mesh, topology, 0));
  TargetField targets = TargetsFromField(before);
  program::EditDescription edit = x.edit(mesh, size);
  if (edit.op == "clamp") {  // the README's interval: p5 of κ2, p95 of κ1
    edit.min = Percentile(before.k2, 5);
    edit.max = Percentile(before.k1, 95);
  }
  program::ApplyEdit(edit, {mesh, topology, one_ring}, targets);

  ReconstructionOptions options = program::SolverOptionsFromFlags();
  if (FLAGS_reduced) {
    options.max_outer_iterations = 1;
    options.max_lm_iterations = 8;
  }
  options.interrupted = [] { return program::interrupts::Interrupted(); };
  options.progress = program::PrintProgress;
  std::printf("%s: %s, %d vertices\n", x.name.c_str(), path.substr(path.rfind('/') + 1).c_str(), mesh.num_vertices());
  const ReconstructionResult result = Reconstruct(mesh, {targets}, Fixed(mesh, topology, x.fixing), options);
  if (result.report.interrupted) return {};  // the caller stops
  const CurvatureField after = ComputeCurvatureField(result.mesh, topology, BuildRegions(mesh, topology, 0));

  // Renders and plots: one view, one color range for the three plots.
  const std::string stem = FLAGS_out + "/" + x.name;
  const std::vector<double> h[3] = {MeanCurvature(before.k1, before.k2), MeanCurvature(targets.k1, targets.k2),
                                    MeanCurvature(after.k1, after.k2)};
  std::vector<double> magnitudes;
  for (double value : h[0]) magnitudes.push_back(std::abs(value));
  const double range = std::max(Percentile(magnitudes, 95), 1e-12);
  RenderOptions view;
  view.width = view.height = 360;
  const std::vector<std::array<std::uint8_t, 3>> gray(mesh.num_vertices(), {200, 200, 200});
  files.push_back({stem + "_before.png", EncodePng(RenderMesh(mesh, gray, view))});
  files.push_back({stem + "_after.png", EncodePng(RenderMesh(result.mesh, gray, view))});
  const char* names[3] = {"original", "target", "achieved"};
  for (int k = 0; k < 3; ++k)
    files.push_back({stem + "_" + names[k] + ".png",
                     EncodePng(RenderMesh(k == 2 ? result.mesh : mesh, DivergingColors(h[k], range), view))});
  files.push_back({stem + ".ply", MeshFileContent(stem + ".ply", result.mesh)});

  Outcome o;
  o.sigma = result.report.sigma;
  o.seconds = result.report.total_seconds;
  o.angle_rms = result.report.angle_change_rms_degrees;
  o.lm_iterations = result.report.lm_iterations;
  o.rejected_steps = result.report.rejected_lm_steps;
  o.smallest_angle = result.report.smallest_angle_degrees;
  o.flipped = result.report.flipped_faces;
  o.degenerate = result.report.degenerate_faces;
  o.vertices = mesh.num_vertices();
  o.mesh = path.substr(path.rfind('/') + 1);
  return o;
}

int Reproduce() {
  const std::vector<Experiment> experiments = Experiments();
  if (FLAGS_list) {
    for (const Experiment& x : experiments)
      std::printf("%-20s %-18s %s\n", x.name.c_str(), x.figure.c_str(), x.description.c_str());
    return program::kExitOk;
  }
  if (FLAGS_out.empty()) {
    std::fprintf(stderr, "cdsp_reproduce: error: --out=DIR is required\n");
    return program::kExitUsage;
  }
  RequireWritableFolder(FLAGS_out);
  std::vector<std::string> only;
  std::stringstream names(FLAGS_only);
  for (std::string name; std::getline(names, name, ',');) only.push_back(name);
  for (const std::string& name : only) {
    bool known = false;
    for (const Experiment& x : experiments) known = known || x.name == name;
    if (!known) throw InvalidInputError("--only: no experiment '" + name + "' (see --list)");
  }

  JsonWriter json;
  json.BeginObject();
  json.Key("reduced").Value(FLAGS_reduced);
  json.Key("experiments").BeginArray();
  std::vector<FileContent> files;
  std::string table;
  auto add_row = [&table](const char* format, auto... values) {
    char row[256];
    std::snprintf(row, sizeof row, format, values...);
    table += row;
  };
  add_row("%-20s %-14s %8s %8s %8s %6s %8s %9s %8s\n", "experiment", "mesh", "vertices", "sigma", "paper", "LM",
          "rejected", "min angle", "seconds");
  for (const Experiment& x : experiments) {
    if (!only.empty() && std::find(only.begin(), only.end(), x.name) == only.end()) continue;
    const Outcome o = Run(x, files);
    if (program::interrupts::Interrupted()) {
      std::fprintf(stderr, "cdsp_reproduce: stopped in %s; nothing written\n", x.name.c_str());
      return program::interrupts::ExitCode();
    }
    add_row("%-20s %-14s %8d %8.3f %8.3f %6d %8d %9.2f %8.1f\n", x.name.c_str(), o.mesh.c_str(), o.vertices, o.sigma,
            x.paper_sigma, o.lm_iterations, o.rejected_steps, o.smallest_angle, o.seconds);
    json.BeginObject();
    json.Key("name").Value(x.name);
    json.Key("figure").Value(x.figure);
    json.Key("edit").Value(x.description);
    json.Key("mesh").Value(o.mesh);
    json.Key("vertices").Value(o.vertices);
    json.Key("sigma").Value(o.sigma);
    json.Key("paper_sigma").Value(x.paper_sigma);
    json.Key("lm_iterations").Value(o.lm_iterations);
    json.Key("rejected_lm_steps").Value(o.rejected_steps);
    json.Key("smallest_angle_degrees").Value(o.smallest_angle);
    json.Key("angle_change_rms_degrees").Value(o.angle_rms);
    json.Key("flipped_faces").Value(o.flipped);
    json.Key("degenerate_faces").Value(o.degenerate);
    json.Key("seconds").Value(o.seconds);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  files.push_back({FLAGS_out + "/summary.json", json.str()});
  program::WriteOutputs(files);
  std::printf("\n%s", table.c_str());
  std::printf("wrote %zu files to %s\n", files.size(), FLAGS_out.c_str());
  return program::kExitOk;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  cdsp::program::UsePassiveOpenMpWaiting(argv);
  cdsp::program::ParseCommandLine(
      "Runs the paper's experiments and compares σ with its values.\n"
      "Usage: cdsp_reproduce --out=DIR [--only=NAME,...] [--reduced] [--list]",
      &argc, &argv);
  cdsp::program::interrupts::Install("cdsp_reproduce", 1.5);
  return cdsp::program::RunProgram("cdsp_reproduce", cdsp::Reproduce);
}
