// cdsp_edit: edit a mesh's principal curvatures and rebuild the surface.
//
//   cdsp_edit --input=MESH --output=MESH --op=OP [edit flags]
//   [--report=FILE.json]
//             [--plots=DIR] [--fix_below=y:VALUE | --fix_boundary |
//             --fix_vertices=FILE]
//
// OP is an edit of the library's table (curvature/edit_table.h; --helpshort
// lists them with one flag per parameter, docs/curvature.md explains them), or
// --spec=FILE.json gives several scales and regions. --which=k1|k2|both
// picks the curvature, --region_center=x,y,z with --region_radius=R or
// --region_vertices=FILE
// limits the edit. Every output is written together at the end, or none:
// Ctrl-C or SIGTERM stops the solve and writes nothing (--save_interrupted=FILE
// keeps the best shape reached so far there).
#include <gflags/gflags.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cdsp/cgal/isotropic_remeshing.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/core/vertex_selection.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/edit_table.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/file_access.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/edit_figure.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"
#include "cdsp/solver/edit_spec.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/remesh_choice.h"
#include "cdsp/solver/report_json.h"
#include "cdsp/web/viewer_page.h"
#include "cli/edit_flags.h"
#include "cli/program_support.h"
#include "cli/solver_flags.h"

DEFINE_string(input, "", "Mesh to edit (.obj, .off, .ply, .stl).");
DEFINE_string(
    output, "",
    "Where to write the result (format by extension; not the input).");
DEFINE_string(report, "", "JSON report to write (optional).");
DEFINE_string(plots, "",
              "Folder for pictures (optional): renders before and after, the "
              "mean curvature of the "
              "original, target and result (PNG and colored PLY), and "
              "NAME_strip.png with all of them.");
DEFINE_string(html, "",
              "Viewer page to write (optional): one HTML file that opens in a "
              "browser from disk, with the input and the result to turn, "
              "colored by their curvatures (docs/studio.md).");
DEFINE_double(
    plot_azimuth, 0,
    "--plots and --html view: turn about the vertical (y) axis, degrees.");
DEFINE_double(
    plot_elevation, 0,
    "--plots and --html view: then turn about the horizontal (x) axis, "
    "degrees.");
DEFINE_int32(plot_size, 320,
             "--plots: side of each picture in NAME_strip.png, in pixels.");
DEFINE_string(op, "", cdsp::program::EditFlagHelp());
// --factor, --value, --min, … : one flag per parameter of the edit table.
static const bool kEditFlags = cdsp::program::RegisterEditFlags(__FILE__);
DEFINE_string(spec, "",
              "A JSON file of targets at several scales and edits in several "
              "regions (instead of --op; see docs/solver.md).");
DEFINE_string(which, "both", "Curvature the edit changes: k1, k2 or both.");
DEFINE_double(scale, 0,
              "Scale of the targets, in average one-ring radii (0: smallest).");
DEFINE_string(region_center, "",
              "Edit only within --region_radius of this point x,y,z.");
DEFINE_double(region_radius, 0,
              "Radius of the edit region (with --region_center).");
DEFINE_string(region_vertices, "",
              "Edit only these vertices (a file of vertex ids).");
DEFINE_string(
    fix_below, "",
    "Fix vertices with a coordinate below a value, as AXIS:VALUE (x, y or z).");
DEFINE_double(fix_lowest, 0,
              "Fix the lowest PERCENT % of the vertices along y (those at or "
              "below that percentile, as cdsp_reproduce fixes a base).");
DEFINE_bool(fix_boundary, false, "Fix every boundary vertex.");
DEFINE_string(fix_vertices, "", "Fix these vertices (a file of vertex ids).");
DEFINE_string(save_interrupted, "",
              "When interrupted (Ctrl-C, SIGTERM), write the best shape "
              "reached so far to this file (never to "
              "--output; the other outputs are not written).");
DEFINE_string(remesh, "auto",
              "Solve on a well-shaped remeshed copy of the input (the output "
              "then has its vertices and faces): on, off, or auto (when the "
              "input has a corner under 5 degrees and its triangles stalled "
              "the solve, solve again on the remeshed copy and keep the "
              "better result). Not with vertex ids (--fix_vertices, "
              "--region_vertices, a spec's vertices).");
DEFINE_double(remesh_edge_length, 0,
              "The remeshed copy's edge length (0: the input's mean edge "
              "length).");
DEFINE_bool(quiet, false, "Print only the result line.");
DEFINE_bool(strict, false,
            "Exit with code 6 when the result falls far short of its targets "
            "(sigma below half of its bound, or a level far below the coarser "
            "one); the outputs are written either way.");

namespace cdsp {
namespace {

std::vector<int> ReadVertexIds(const std::string& path, int num_vertices) {
  std::istringstream in(ReadFileContent(path));
  std::vector<int> ids;
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const long id = std::strtol(token.c_str(), &end, 10);
    if (*end != '\0')
      throw InvalidInputError(path + ": '" + token + "' is not a vertex id");
    if (id < 0 || id >= num_vertices)
      throw InvalidInputError(path + ": vertex " + token +
                              " does not exist (the mesh has " +
                              std::to_string(num_vertices) + " vertices)");
    ids.push_back(static_cast<int>(id));
  }
  return ids;
}

// The same file, whether or not `b` exists yet.
bool SameFile(const std::string& a, const std::string& b) {
  auto resolve = [](const std::string& path) {
    char* real = ::realpath(path.c_str(), nullptr);
    if (real != nullptr) {
      std::string out = real;
      std::free(real);
      return out;
    }
    const std::size_t slash = path.rfind('/');
    const std::string folder =
        slash == std::string::npos ? "." : path.substr(0, slash);
    char* dir = ::realpath(folder.c_str(), nullptr);
    std::string out =
        (dir != nullptr ? std::string(dir) : folder) + "/" +
        (slash == std::string::npos ? path : path.substr(slash + 1));
    std::free(dir);
    return out;
  };
  return resolve(a) == resolve(b);
}

// The targets a spec file describes (solver/edit_spec.h).
MultiScaleTargets TargetsFromSpecFile(const std::string& path,
                                      const EditContext& context) {
  return TargetsFromSpec(ReadFileContent(path), context, path);
}

std::vector<bool> FixedVertices(const Mesh& mesh,
                                const MeshTopology& topology) {
  VertexSelection selection;
  if (!FLAGS_fix_below.empty())
    ParseBelow(FLAGS_fix_below, "--fix_below", selection);
  selection.boundary = FLAGS_fix_boundary;
  selection.lowest_percent = FLAGS_fix_lowest;
  if (!FLAGS_fix_vertices.empty())
    selection.vertices = ReadVertexIds(FLAGS_fix_vertices, mesh.num_vertices());
  return SelectVertices(mesh, topology, selection);
}

// The paper's Figure 5 (render/edit_figure.h) for the first scale's
// targets, measured at that scale.
void AddPlots(const Mesh& mesh, const ReconstructionResult& result,
              const TargetField& targets, const std::string& op,
              const ReconstructionOptions& options,
              std::vector<FileContent>& files) {
  const MeshTopology topology = BuildTopology(mesh);
  const RegionSet regions =
      BuildRegions(mesh, topology, targets.radius, options.region_reach);
  FigureOptions figure;
  figure.view.azimuth_degrees = FLAGS_plot_azimuth;
  figure.view.elevation_degrees = FLAGS_plot_elevation;
  figure.panel_size = FLAGS_plot_size;
  figure.title =
      EditTitle(program::FileStem(FLAGS_input), op, result.report.sigma);
  const CurvatureField before =
      ComputeCurvatureField(mesh, topology, regions, options.principal_rule);
  const CurvatureField after = ComputeCurvatureField(
      result.mesh, topology, regions, options.principal_rule);
  std::vector<FigurePanel> panels =
      EditPanels(mesh, result.mesh, MeanCurvatures(before.k1, before.k2),
                 TargetMeanCurvatures(targets, before),
                 MeanCurvatures(after.k1, after.k2));
  MarkResultVertices(result.report.flagged_vertices, panels);
  const std::vector<FileContent> pictures = FigureFiles(
      panels, figure, FLAGS_plots + "/" + program::FileStem(FLAGS_input) + "_",
      true);
  files.insert(files.end(), pictures.begin(), pictures.end());
}

// What the command line gets wrong before anything is read ("" if nothing).
std::string UsageProblem() {
  if (FLAGS_input.empty() || FLAGS_output.empty() ||
      (FLAGS_op.empty() && FLAGS_spec.empty()))
    return "--input, --output and --op (or --spec) are required";
  if (!FLAGS_op.empty() && !FLAGS_spec.empty())
    return "give --op or --spec, not both";
  if (SameFile(FLAGS_input, FLAGS_output))
    return "--output is the input file; cdsp_edit never overwrites its input";
  if (!FLAGS_region_center.empty() && !FLAGS_region_vertices.empty())
    return "give --region_center or --region_vertices, not both";
  if (FLAGS_remesh != "on" && FLAGS_remesh != "off" && FLAGS_remesh != "auto")
    return "--remesh must be on, off or auto, not '" + FLAGS_remesh + "'";
  if (FLAGS_remesh == "on" &&
      (!FLAGS_fix_vertices.empty() || !FLAGS_region_vertices.empty()))
    return "--remesh=on changes the vertices, so --fix_vertices and "
           "--region_vertices cannot name them; select by position "
           "(--fix_below, --region_center) or give --remesh=off";
  if (!(FLAGS_remesh_edge_length >= 0) ||
      !std::isfinite(FLAGS_remesh_edge_length))
    return "--remesh_edge_length must be a finite number, not negative";
  if (!FLAGS_save_interrupted.empty() &&
      (SameFile(FLAGS_save_interrupted, FLAGS_input) ||
       SameFile(FLAGS_save_interrupted, FLAGS_output)))
    return "--save_interrupted must name a file other than --input and "
           "--output";
  return "";
}

// Everything that would fail after the solve fails now: unknown extensions,
// outputs that cannot be written, values the pictures would refuse.
void CheckOutputs() {
  MeshFormatFromPath(FLAGS_output);
  if (!FLAGS_save_interrupted.empty())
    MeshFormatFromPath(FLAGS_save_interrupted);
  for (const std::string* path :
       {&FLAGS_output, &FLAGS_report, &FLAGS_html, &FLAGS_save_interrupted})
    if (!path->empty()) RequireWritableLocation(*path);
  if (!FLAGS_plots.empty()) RequireWritableFolder(FLAGS_plots);
  if (FLAGS_plot_size < 16 || FLAGS_plot_size > 4096)
    throw InvalidInputError("--plot_size must be between 16 and 4096 pixels");
  if (!(FLAGS_scale >= 0) || !std::isfinite(FLAGS_scale))
    throw InvalidInputError("--scale must be a finite number, not negative");
  if (!FLAGS_spec.empty() &&
      (!FLAGS_region_center.empty() || !FLAGS_region_vertices.empty()))
    throw InvalidInputError(
        "--spec carries its own regions; drop --region_center and "
        "--region_vertices");
}

// --region_center with --region_radius, or --region_vertices (empty: none).
std::vector<bool> EditRegion(const Mesh& mesh) {
  if (!FLAGS_region_vertices.empty())
    return RequireSomeVertex(
        SelectVertices(mesh.num_vertices(), ReadVertexIds(FLAGS_region_vertices,
                                                          mesh.num_vertices())),
        FLAGS_region_vertices);
  if (FLAGS_region_center.empty()) return {};
  Eigen::Vector3d center;
  char comma1, comma2;
  std::istringstream text(FLAGS_region_center);
  if (!(text >> center.x() >> comma1 >> center.y() >> comma2 >> center.z()) ||
      comma1 != ',' || comma2 != ',')
    throw InvalidInputError("--region_center must be x,y,z, not '" +
                            FLAGS_region_center + "'");
  if (!(FLAGS_region_radius > 0))
    throw InvalidInputError(
        "--region_radius must be positive with --region_center");
  return RequireSomeVertex(SelectBall(mesh, center, FLAGS_region_radius),
                           "the region (--region_center, --region_radius)");
}

// The targets of --spec, or of --op at --scale; `op` names them, `region`
// is the edit's region (empty: none).
MultiScaleTargets BuildTargets(const EditContext& c, std::string* op,
                               std::vector<bool>* region) {
  if (!FLAGS_spec.empty()) {
    *op = "spec";
    return TargetsFromSpecFile(FLAGS_spec, c);
  }
  EditRequest edit = program::EditFromFlags(FLAGS_op, FLAGS_which);
  edit.selection = *region = EditRegion(c.mesh);
  TargetField targets = TargetsFromField(ComputeCurvatureField(
      c.mesh, c.topology,
      BuildRegions(c.mesh, c.topology, FLAGS_scale * c.one_ring, c.reach),
      c.rule));
  ApplyEdit(edit, c, targets);
  *op = edit.name;
  return {std::move(targets)};
}

// Ctrl-C or SIGTERM: nothing written, or only the best shape so far.
int ReportInterruption(const ReconstructionResult& result) {
  const ReconstructionReport& r = result.report;
  if (FLAGS_save_interrupted.empty()) {
    std::fprintf(stderr,
                 "cdsp_edit: stopped after %d LM iterations; nothing written\n",
                 r.lm_iterations);
  } else {
    program::WriteOutputs(
        {{FLAGS_save_interrupted,
          MeshFileContent(FLAGS_save_interrupted, result.mesh)}});
    std::fprintf(stderr,
                 "cdsp_edit: stopped after %d LM iterations (sigma %.4f); "
                 "wrote the best shape so far to %s, nothing else\n",
                 r.lm_iterations, r.sigma, FLAGS_save_interrupted.c_str());
  }
  return program::interrupts::ExitCode();
}

// The solver's report (solver/report_json.h) and what this run was.
nlohmann::ordered_json ReportJson(const ReconstructionReport& r,
                                  const ReconstructionOptions& options,
                                  const Mesh& mesh, const std::string& op,
                                  double one_ring) {
  nlohmann::ordered_json j = ReportToJson(r);
  j["input"] = FLAGS_input;
  j["output"] = FLAGS_output;
  j["vertices"] = mesh.num_vertices();
  j["faces"] = mesh.num_faces();
  j["op"] = op;
  j["which"] = FLAGS_spec.empty() ? FLAGS_which : std::string("spec");
  j["spec"] = FLAGS_spec;
  j["scale"] = FLAGS_scale;
  j["region_radius"] = FLAGS_scale * one_ring;
  j["options"] = OptionsToJson(options);
  if (FLAGS_spec.empty()) {
    // Every parameter of the table, given or default.
    nlohmann::ordered_json& edit = j["edit"];
    for (const EditParameter& p : EditParameters())
      edit[p.name] = program::EditFlagValue(p.name);
    edit["region_center"] = FLAGS_region_center;
    edit["region_radius"] = FLAGS_region_radius;
    edit["region_vertices"] = FLAGS_region_vertices;
  }
  j["fixed"] = {{"below", FLAGS_fix_below},
                {"lowest_percent", FLAGS_fix_lowest},
                {"boundary", FLAGS_fix_boundary},
                {"vertices_file", FLAGS_fix_vertices}};
  return j;
}

// What the shape sanity found: a warning where a measure passes the spike
// level (σ may be high all the same), a note where only some edges or
// vertices pass the counts' thresholds.
void PrintShapeSanity(const ReconstructionReport& r, const Mesh& mesh) {
  if (r.new_creases > 0)
    std::printf(
        "%s: %d new creases (%.2f %% of the judged edges: bends grown past "
        "%g to over %g degrees, largest growth %.0f)%s; --plots marks them\n",
        r.new_crease_share > kCreaseShareLimit
            ? "warning: the result has shards, facets or torn rims"
            : "note: shape sanity",
        r.new_creases, 100 * r.new_crease_share, kCreaseGrowthDegrees,
        kCreaseDegrees, r.max_bend_growth_degrees,
        r.new_crease_share > kCreaseShareLimit ? "" : ", few");
  if (r.stretched_edges == 0 && r.rough_vertices == 0) return;
  auto where = [&mesh](int v) {
    if (v < 0) return std::string("-");
    const Eigen::Vector3d p = mesh.vertex(v);
    char text[128];
    std::snprintf(text, sizeof text, "vertex %d at (%.4g, %.4g, %.4g)", v,
                  p.x(), p.y(), p.z());
    return std::string(text);
  };
  const bool spikes = r.max_stretch_contrast > kSpikeLevel ||
                      r.max_displacement_roughness > kSpikeLevel;
  std::printf(
      "%s: %d edges stretched over %g times their surroundings (largest "
      "%.3g, %s) and %d vertices displaced over %g edge lengths from "
      "theirs (largest %.3g, %s)%s%g; --plots marks them\n",
      spikes ? "warning: the result has spikes or flung vertices"
             : "note: shape sanity",
      r.stretched_edges, kStretchContrastLimit, r.max_stretch_contrast,
      where(r.worst_stretch_vertex).c_str(), r.rough_vertices, kRoughnessLimit,
      r.max_displacement_roughness, where(r.worst_roughness_vertex).c_str(),
      spikes ? ", past the spike level of " : ", below the spike level of ",
      kSpikeLevel);
}

// The report's shortfall, with what to try.
void PrintShortfall(const ReconstructionReport& r) {
  if (r.shortfall.empty()) return;
  std::printf("warning: the solve fell short: %s\n", r.shortfall.c_str());
  if (2 * r.rejected_by_guard > r.lm_iterations)
    std::printf(
        "  most steps would have folded faces: the targets may ask for more "
        "than these triangles can carry; try a coarser --scale, a milder "
        "edit, or --remesh=on\n");
  if (!r.levels.empty())
    std::printf(
        "  a finer level fell short of its coarser one: try "
        "--level_sigma_gain=0.001 or --levels=1\n");
  if (r.stop_reason == StopReason::kOuterIterationLimit)
    std::printf(
        "  it was still gaining: try a larger --max_outer_iterations\n");
}

void PrintResult(const ReconstructionReport& r, const Mesh& mesh) {
  std::printf(
      "sigma %.4f, %d outer and %d LM iterations (%d rejected), %.1f s; wrote "
      "%s\n",
      r.sigma, r.outer_iterations, r.lm_iterations, r.rejected_lm_steps,
      r.total_seconds, FLAGS_output.c_str());
  std::printf(
      "moved at most %.1f %% of the diagonal; rescaled by %.3g and placed "
      "best, at most %.1f %%\n",
      100 * r.max_displacement_relative, r.similarity_scale,
      100 * r.max_shape_change_relative);
  if (r.unreachable_targets > 0)
    std::printf(
        "note: %d targets lie where every vertex that moves the curvature is "
        "fixed; no solve can reach sigma above %.4f\n",
        r.unreachable_targets, r.sigma_bound);
  if (r.sliver_faces > 0)
    std::printf(
        "note: %d faces have a corner below the sliver angle (smallest %.2f "
        "degrees): slivers the angle barrier did not prevent; see "
        "--angle_barrier_weight\n",
        r.sliver_faces, r.smallest_angle_degrees);
  if (r.stopped_at_shape_bound)
    std::printf(
        "note: the evolution stopped after %d outer iterations because the "
        "next one passed the shape bound (a spike or a flung vertex; "
        "--shape_bound, docs/solver.md \"Spikes\")\n",
        r.outer_iterations);
  PrintShapeSanity(r, mesh);
  PrintShortfall(r);
}

// One solve of the request on `mesh` (the input, or its remeshed copy),
// with what the outputs need.
struct Solved {
  Mesh mesh;
  double one_ring = 0;
  std::string op;
  std::vector<bool> region, fixed;
  ReconstructionResult result;
};

Solved SolveOn(Mesh mesh, ReconstructionOptions options) {
  Solved s;
  s.mesh = std::move(mesh);
  const MeshTopology topology = BuildTopology(s.mesh);
  s.one_ring = AverageOneRingRadius(s.mesh, topology);
  const MultiScaleTargets targets =
      BuildTargets({s.mesh, topology, s.one_ring, options.principal_rule,
                    options.region_reach},
                   &s.op, &s.region);
  s.fixed = FixedVertices(s.mesh, topology);
  if (!FLAGS_quiet) {
    std::printf(
        "%s: %d vertices (%d fixed), op %s, scale %g (radius %.4g)\n",
        FLAGS_input.c_str(), s.mesh.num_vertices(),
        static_cast<int>(std::count(s.fixed.begin(), s.fixed.end(), true)),
        s.op.c_str(), FLAGS_scale, FLAGS_scale * s.one_ring);
    options.progress = program::PrintProgress;
  }
  options.interrupted = [] { return program::interrupts::Interrupted(); };
  s.result = Reconstruct(s.mesh, targets, s.fixed, options);
  return s;
}

// Whether the request names vertices by id, which a remeshed copy does not
// have: --fix_vertices, --region_vertices, or a spec's "vertices" region.
bool NamesVertexIds() {
  if (!FLAGS_fix_vertices.empty() || !FLAGS_region_vertices.empty())
    return true;
  if (FLAGS_spec.empty()) return false;
  const std::function<bool(const nlohmann::json&)> has_ids =
      [&has_ids](const nlohmann::json& j) {
        if (j.is_object())
          for (const auto& [key, value] : j.items())
            if (key == "vertices" || has_ids(value)) return true;
        if (j.is_array())
          for (const auto& value : j)
            if (has_ids(value)) return true;
        return false;
      };
  return has_ids(
      nlohmann::json::parse(ReadFileContent(FLAGS_spec), nullptr, false));
}

// The remeshed copy of `input`, and what the report says of it.
Mesh RemeshedInput(const Mesh& input, nlohmann::ordered_json& note) {
  RemeshOptions remeshing;
  remeshing.edge_length = FLAGS_remesh_edge_length > 0
                              ? FLAGS_remesh_edge_length
                              : MeanEdgeLength(input);
  Mesh working = RemeshIsotropic(input, remeshing);
  note["used"] = true;
  note["edge_length"] = remeshing.edge_length;
  note["vertices"] = working.num_vertices();
  note["smallest_angle_degrees"] = SmallestAngleDegrees(working);
  if (!FLAGS_quiet)
    std::printf(
        "remeshed the input: %d vertices, smallest angle %.2f degrees (the "
        "input's %d vertices: %.2f), edge length %.4g\n",
        working.num_vertices(), SmallestAngleDegrees(working),
        input.num_vertices(), SmallestAngleDegrees(input),
        remeshing.edge_length);
  return working;
}

// --remesh: on the input, on its remeshed copy, or (auto) on the copy when
// the input's triangles stalled the solve. `note` is the report's "remesh".
Solved SolveRequest(const Mesh& input, const ReconstructionOptions& options,
                    nlohmann::ordered_json& note) {
  note = {{"mode", FLAGS_remesh},
          {"used", false},
          {"input_vertices", input.num_vertices()},
          {"input_smallest_angle_degrees", SmallestAngleDegrees(input)}};
  if (FLAGS_remesh == "on") {
    if (NamesVertexIds())  // the flags' ids were refused before reading
      throw InvalidInputError(
          FLAGS_spec + ": a region names vertices by id, which --remesh=on's "
          "copy does not have; give it a center and radius, or --remesh=off");
    return SolveOn(RemeshedInput(input, note), options);
  }
  Solved s = SolveOn(input, options);
  const ReconstructionReport& first = s.result.report;
  if (FLAGS_remesh == "off" || !WorthRemeshing(input, first) ||
      program::interrupts::Interrupted())
    return s;
  const char* why = "the input's triangles stalled the solve";
  if (NamesVertexIds()) {
    std::printf(
        "note: %s, but the request names vertex ids, which a remeshed copy "
        "does not have: not remeshed\n",
        why);
    return s;
  }
  const auto flagged = [](const ReconstructionReport& r) {
    return static_cast<int>(r.flagged_vertices.size());
  };
  note["first_sigma"] = first.sigma;
  note["first_lm_iterations"] = first.lm_iterations;
  note["first_rejected_lm_steps"] = first.rejected_lm_steps;
  note["first_flagged_vertices"] = flagged(first);
  std::printf(
      "note: %s (sigma %.4f, %d of %d LM steps refused): solving again on a "
      "remeshed copy (--remesh=off keeps the input's)\n",
      why, first.sigma, first.rejected_lm_steps, first.lm_iterations);
  Solved remeshed = SolveOn(RemeshedInput(input, note), options);
  const ReconstructionReport& copy = remeshed.result.report;
  if (KeepRemeshed(first, copy) || program::interrupts::Interrupted())
    return remeshed;
  std::printf(
      "note: the remeshed copy reached sigma %.4f with %d flagged vertices "
      "(the input's: %.4f, %d): kept the input's result\n",
      copy.sigma, flagged(copy), first.sigma, flagged(first));
  note["used"] = false;
  note["remeshed_sigma"] = copy.sigma;
  note["remeshed_flagged_vertices"] = flagged(copy);
  return s;
}

int Edit() {
  const std::string usage = UsageProblem();
  if (!usage.empty()) {
    std::fprintf(stderr, "cdsp_edit: error: %s\n", usage.c_str());
    return program::kExitUsage;
  }
  CheckOutputs();
  program::interrupts::SetWaitForProgram(!FLAGS_save_interrupted.empty());
  const ReconstructionOptions options = program::SolverOptionsFromFlags();
  nlohmann::ordered_json remesh_note;
  const Solved s = SolveRequest(ReadMesh(FLAGS_input), options, remesh_note);
  const ReconstructionResult& result = s.result;
  if (program::interrupts::Interrupted()) return ReportInterruption(result);

  std::vector<FileContent> files;
  files.push_back({FLAGS_output, MeshFileContent(FLAGS_output, result.mesh)});
  if (!FLAGS_plots.empty())
    AddPlots(s.mesh, result, result.targets[0], s.op, options, files);
  nlohmann::ordered_json report =
      ReportJson(result.report, options, s.mesh, s.op, s.one_ring);
  report["remesh"] = remesh_note;
  if (!FLAGS_report.empty())
    files.push_back({FLAGS_report, report.dump() + "\n"});
  if (!FLAGS_html.empty()) {
    ViewerPage page = EditViewerPage(
        EditTitle(program::FileStem(FLAGS_input), s.op, result.report.sigma),
        s.mesh, result.mesh, &result.targets[0], s.fixed, s.region,
        result.report.flagged_vertices, options, report);
    page.azimuth_degrees = FLAGS_plot_azimuth;
    page.elevation_degrees = FLAGS_plot_elevation;
    files.push_back({FLAGS_html, ViewerHtml(page)});
  }
  program::WriteOutputs(files);
  PrintResult(result.report, s.mesh);
  if (FLAGS_strict && !result.report.shortfall.empty())
    return program::kExitShortfall;
  return program::kExitOk;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  cdsp::program::UsePassiveOpenMpWaiting(argv);
  cdsp::program::ParseCommandLine(
      "Edits the principal curvatures of a mesh and rebuilds the surface that "
      "best matches them.\nUsage: cdsp_edit --input=MESH --output=MESH --op=OP "
      "[--report=FILE.json] [--plots=DIR] [edit and solver flags]",
      &argc, &argv);
  // An interrupted solve stops at its next iteration; 1.5 s covers one on
  // meshes up to about 50k vertices, larger ones end without waiting.
  cdsp::program::interrupts::Install("cdsp_edit", 1.5);
  return cdsp::program::RunProgram("cdsp_edit", cdsp::Edit);
}
