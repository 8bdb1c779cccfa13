// cdsp_reproduce: the paper's experiments, side by side with its σ values.
//
//   cdsp_reproduce --out=DIR [--only=NAME,...] [--reduced] [--list] [solver
//   flags]
//
// Each experiment edits a mesh's curvatures (at one scale or two), rebuilds
// the surface and measures σ with the library's score on the result. For
// each it writes the result mesh, renders before and after in one view, the
// mean-curvature plots original / target / achieved, and all of them in one
// row (NAME_strip.png); Figure 7 adds a κ2 histogram, Figure 8 the noisy
// input, OpenMesh's Laplacian and Taubin smoothing and their errors against
// the clean mesh. DIR/summary.json collects σ (ours and the paper's), the
// solve's figures and the times, and a table is printed at the end.
// --reduced runs every experiment on a small mesh with few iterations (the
// test of this program); docs/reproduction.md shows a full run.
#include <gflags/gflags.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cdsp/core/denoising.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/core/vertex_selection.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/edit_table.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/file_access.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_statistics.h"
#include "cdsp/openmesh/openmesh_conversion.h"
#include "cdsp/openmesh/openmesh_smoothing.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/edit_figure.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/report_json.h"
#include "cdsp/web/viewer_page.h"
#include "cli/program_support.h"
#include "cli/solver_flags.h"

DEFINE_string(out, "", "Folder for the results (must exist).");
DEFINE_string(
    only, "",
    "Run only these experiments (comma-separated names; see --list).");
DEFINE_bool(
    reduced, false,
    "Small meshes and few iterations: checks that every experiment runs.");
DEFINE_double(
    noise, 0.1,
    "Figure 8: the noise's standard deviation, in mean edge lengths.");
DEFINE_uint64(noise_seed, 1,
              "Figure 8: the noise's seed (each gives its own draw, the same "
              "on every platform).");
DEFINE_int32(strip_size, 320,
             "Side of each picture in NAME_strip.png (every render and plot in "
             "a row), in pixels.");
DEFINE_bool(list, false, "List the experiments and exit.");
DEFINE_bool(html, false,
            "Also write a viewer page per experiment (NAME.html: input and "
            "result to turn, colored by their curvatures) and index.html.");
DEFINE_string(cgal_meshes, CDSP_CGAL_MESH_DIR,
              "Folder of the libcgal-demo meshes.");
namespace cdsp {
namespace {

constexpr double kNoPaperValue = std::numeric_limits<double>::quiet_NaN();

enum class Fixing { kNone, kLowest5Percent, kBoundary };

// What an experiment's targets are built from.
struct Setup {
  const Mesh& mesh;
  const MeshTopology& topology;
  double one_ring;               // AverageOneRingRadius: the unit of scales
  double size;                   // half the bounding-box diagonal
  const CurvatureField& before;  // at the smallest scale
  PrincipalRule rule;            // for every field the targets need
  RegionReach reach;             // for every region above the smallest scale
};
using TargetBuilder = std::function<MultiScaleTargets(const Setup&)>;

struct Experiment {
  std::string name;
  std::string figure;       // where the paper shows it
  std::string description;  // the edit, as the paper writes it
  double paper_sigma = kNoPaperValue;
  std::string mesh, reduced_mesh;  // mesh specs (MeshFromSpec)
  Fixing fixing = Fixing::kNone;
  TargetBuilder targets;
  std::optional<MetricTerm>
      metric;  // the experiment's own, whatever --metric says
  std::optional<PrincipalRule> rule;  // the same for --principal_rule
  // The experiment's own first trust radius, whatever --initial_trust_radius
  // says (Figure 8: a noisy input's first Gauss–Newton step is unreliable).
  std::optional<double> initial_trust_radius;
  // The experiment's own angle barrier weight, whatever
  // --angle_barrier_weight says.
  std::optional<double> angle_barrier_weight;
  std::optional<double> hinge_barrier_weight;  // the same for the hinges
  std::optional<double> min_sigma_gain;        // and for --min_sigma_gain
  std::optional<double> max_trust_radius;      // and --max_trust_radius
  // --reduced: outer iterations (an experiment that moves slowly needs more
  // to show that it moves the right way).
  int reduced_outer_iterations = 8;
  bool k2_histogram = false;  // also NAME_k2_histogram.svg (Figure 7)
  // Sets the renders' frame where the change is local (none: the whole mesh).
  std::function<void(const Mesh&, RenderOptions&)> close_up;
  double azimuth = 0, elevation = 0;  // the renders' view (RenderOptions)
  // > 0: a denoising comparison (Figure 8). The mesh gets Gaussian noise
  // along its normals of this many mean edge lengths; the experiment's
  // targets are built on the noisy mesh, and OpenMesh's Laplacian and
  // Taubin smoothing run on it too.
  double noise = 0;
};

// One edit at the smallest scale, as cdsp_edit --op makes it.
TargetBuilder AtSmallestScale(std::function<EditRequest(const Setup&)> edit) {
  return [edit](const Setup& s) {
    TargetField targets = TargetsFromField(s.before);
    ApplyEdit(edit(s), {s.mesh, s.topology, s.one_ring, s.rule, s.reach},
              targets);
    return MultiScaleTargets{targets};
  };
}

EditRequest Op(const std::string& op, Which which = Which::kBoth) {
  EditRequest e;
  e.name = op;
  e.which = which;
  return e;
}

TargetBuilder Simple(const std::string& op, Which which = Which::kBoth) {
  return AtSmallestScale([=](const Setup&) { return Op(op, which); });
}

// The terrain's "center region": vertices within an eighth of the
// horizontal extent of the highest vertex (y up), measured across x and z.
struct PeakDisk {
  Eigen::Vector3d peak;
  double radius;
  std::vector<bool> inside;
};

PeakDisk PeakDiskOf(const Mesh& mesh) {
  int peak = 0;
  Eigen::Vector2d low(1e300, 1e300), high(-1e300, -1e300);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertex(v);
    if (p.y() > mesh.vertex(peak).y()) peak = v;
    low = low.cwiseMin(Eigen::Vector2d(p.x(), p.z()));
    high = high.cwiseMax(Eigen::Vector2d(p.x(), p.z()));
  }
  PeakDisk disk{mesh.vertex(peak), 0.125 * (high - low).norm(),
                std::vector<bool>(mesh.num_vertices())};
  const Eigen::Vector2d center(disk.peak.x(), disk.peak.z());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    disk.inside[v] =
        (Eigen::Vector2d(mesh.vertex(v).x(), mesh.vertex(v).z()) - center)
            .norm() <= disk.radius;
  return disk;
}

// A close-up of the peak's disk (and the flanks just around it).
void FramePeak(const Mesh& mesh, RenderOptions& view) {
  const PeakDisk disk = PeakDiskOf(mesh);
  view.frame_center = {disk.peak.x(), disk.peak.y() - 0.3 * disk.radius,
                       disk.peak.z()};
  view.frame_radius = 1.5 * disk.radius;
}

// The area-weighted mean curvature (κ1 + κ2) / 2 of `field` over `where`.
double MeanCurvatureOver(const CurvatureField& field,
                         const std::vector<bool>& where) {
  double sum = 0, area = 0;
  for (int v = 0; v < field.size(); ++v) {
    if (!where[v]) continue;
    sum += field.area[v] * field.mean(v);
    area += field.area[v];
  }
  return area > 0 ? sum / area : 0;
}

// Figure 6 (b): at `coarse_scale` one-ring radii both curvatures set, in
// the peak's disk, to their mean there (the flanks' curvature spread
// evenly); at the smallest scale the original curvatures or, with
// `keep_detail`, in the disk the original's detail over the new coarse
// curvature: κ − κ_coarse + that mean (the literal reading asks the fine
// scale for the old mountain's own curvature too, which the coarse targets
// forbid).
MultiScaleTargets TerrainMultiScale(const Setup& s, double coarse_scale,
                                    bool keep_detail) {
  const CurvatureField coarse = ComputeCurvatureField(
      s.mesh, s.topology,
      BuildRegions(s.mesh, s.topology, coarse_scale * s.one_ring, s.reach),
      s.rule);
  const std::vector<bool> disk = PeakDiskOf(s.mesh).inside;
  const double mean = MeanCurvatureOver(coarse, disk);
  TargetField wide = TargetsFromField(coarse, &disk);
  SetCurvature(wide, mean);
  TargetField fine = TargetsFromField(s.before);
  for (int v = 0; keep_detail && v < fine.size(); ++v) {
    if (!disk[v]) continue;
    fine.k1[v] += mean - coarse.k1[v];
    fine.k2[v] += mean - coarse.k2[v];
    if (fine.k1[v] < fine.k2[v]) std::swap(fine.k1[v], fine.k2[v]);
  }
  return {fine, wide};
}

// Figure 6 (d): both curvatures in the peak's disk set to their mean there,
// at the smallest scale only.
MultiScaleTargets TerrainSingleScale(const Setup& s) {
  const std::vector<bool> disk = PeakDiskOf(s.mesh).inside;
  TargetField targets = TargetsFromField(s.before);
  SetCurvature(targets, MeanCurvatureOver(s.before, disk),
               {Which::kBoth, &disk});
  return {targets};
}

// The paper gives constants for its models; ours are scaled by 1 / size,
// size the half-diagonal of the mesh's bounding box (a unit sphere: √3).
// The meshes: libcgal-demo's, or generated (docs/reproduction.md).
const char* const kBlob = "cgal:blobby.off";
const char* const kBunny = "cgal:bunny00.off";
const char* const kSmallBunny = "generated:small_bunny";
const char* const kHemisphere = "generated:hemisphere";
const char* const kFandisk = "cgal:fandisk.off";
const char* const kTerrain = "generated:mountain";
const char* const kSmallTerrain = "generated:small_mountain";

TargetBuilder ScaleBy(double factor, Which which) {
  return AtSmallestScale([=](const Setup&) {
    EditRequest e = Op("scale", which);
    e.values["factor"] = factor;
    return e;
  });
}

// κ → value / size: the paper's constants, for a mesh of our size.
TargetBuilder SetTo(double value, Which which) {
  return AtSmallestScale([=](const Setup& s) {
    EditRequest e = Op("set", which);
    e.values["value"] = value / s.size;
    return e;
  });
}

// Figure 8's filter: the bilateral filter of the curvature tensors, of
// spatial width `spatial` one-ring radii and range width `range` times the
// noisy curvatures' median |H|.
TargetBuilder Denoise(double spatial, double range) {
  return AtSmallestScale([=](const Setup& s) {
    EditRequest e = Op("tensor_bilateral");
    e.values["spatial_sigma"] = spatial;
    e.values["range_sigma"] =
        range * MedianAbsMeanCurvature(TargetsFromField(s.before));
    return e;
  });
}

Experiment Make(std::string name, std::string figure, std::string description,
                double paper, std::string mesh, std::string reduced,
                Fixing fixing, TargetBuilder targets) {
  Experiment x;
  x.name = std::move(name);
  x.figure = std::move(figure);
  x.description = std::move(description);
  x.paper_sigma = paper;
  x.mesh = std::move(mesh);
  x.reduced_mesh = std::move(reduced);
  x.fixing = fixing;
  x.targets = std::move(targets);
  return x;
}

// Table 1's rows: Figure 2 on the blob, Figure 5 on the bunny.
std::vector<Experiment> Table1() {
  const std::string t1 = "Figure 2, Table 1", t5 = "Figure 5, Table 1";
  const Fixing low = Fixing::kLowest5Percent;
  return {
      Make("fig2_k1_double", t1, "κ1 → 2κ1", 0.950, kBlob, kBlob, low,
           ScaleBy(2, Which::kK1)),
      Make("fig2_k1_constant", t1, "κ1 → 2 (2 / size here)", 0.944, kBlob,
           kBlob, low, SetTo(2, Which::kK1)),
      Make("fig2_k2_zero", t1, "κ2 → 0", 0.858, kBlob, kBlob, low,
           SetTo(0, Which::kK2)),
      Make("fig2_both_constant", t1, "κ1,2 → 1.5 (1.5 / size here)", 0.999,
           kBlob, kBlob, low, SetTo(1.5, Which::kBoth)),
      Make("fig2_k2_negate", t1, "κ2 → −κ2", 0.988, kBlob, kBlob, low,
           Simple("negate", Which::kK2)),
      Make("fig2_cross_scale", t1, "κ1,2 → κ'1,2 (4 one-ring radii)", 0.994,
           kBlob, kBlob, low, Simple("cross_scale")),
      Make("fig5_clamp", t5, "clamp κ1,2 to [p5 κ2, p95 κ1]", 0.821, kBunny,
           kSmallBunny, low,
           AtSmallestScale([](const Setup& s) {  // the README's interval
             EditRequest e = Op("clamp");
             e.values["min"] = Percentile(s.before.k2, 5);
             e.values["max"] = Percentile(s.before.k1, 95);
             return e;
           })),
      Make("fig5_cross_scale", t5, "cross-scale smoothing (4 one-ring radii)",
           0.963, kBunny, kSmallBunny, low, Simple("cross_scale")),
      Make("fig5_enhance", t5, "feature enhancement (λ 0.5)", 0.721, kBunny,
           kSmallBunny, low, Simple("enhance")),
  };
}

// Figures 4, 6, 7 and 8, which the paper shows without a σ.
std::vector<Experiment> OtherFigures() {
  const double none = kNoPaperValue;
  const std::string noise =
      "bilateral filter of the curvature tensors, 10 steps, on normal noise "
      "(--noise)";
  return {
      Make("fig4_conformal", "Figure 4", "κ × 0.5, conformal metric term", none,
           kHemisphere, kHemisphere, Fixing::kNone, ScaleBy(0.5, Which::kBoth)),
      Make("fig4_isometric", "Figure 4", "κ × 0.5, isometric metric term", none,
           kHemisphere, kHemisphere, Fixing::kNone, ScaleBy(0.5, Which::kBoth)),
      Make("fig6_enhance", "Figure 6 (c)",
           "feature enhancement (λ 0.5), boundary fixed", none, kTerrain,
           kSmallTerrain, Fixing::kBoundary, Simple("enhance")),
      Make("fig6_multi_scale", "Figure 6 (b)",
           "original κ at the smallest scale; at 6 one-ring radii κ1,2 → their "
           "mean in the peak's disk",
           none, kTerrain, kSmallTerrain, Fixing::kBoundary,
           [](const Setup& s) { return TerrainMultiScale(s, 6, false); }),
      Make("fig6_multi_scale_detail", "Figure 6 (b)",
           "the original's detail κ − κ' over the coarse edit at the smallest "
           "scale; at 6 one-ring radii κ1,2 → their mean in the peak's disk",
           none, kTerrain, kSmallTerrain, Fixing::kBoundary,
           [](const Setup& s) { return TerrainMultiScale(s, 6, true); }),
      Make("fig6_single_scale", "Figure 6 (d)",
           "κ1,2 → their mean in the peak's disk (smallest scale)", none,
           kTerrain, kSmallTerrain, Fixing::kBoundary, TerrainSingleScale),
      Make("fig7_one_sided_clamp", "Figure 7", "clamp κ1,2 to [−5 / size, ∞)",
           none, kFandisk, kFandisk, Fixing::kNone,
           AtSmallestScale([](const Setup& s) {
             EditRequest e = Op("clamp");
             e.values["min"] = -5 / s.size;
             return e;
           })),
      // The machine part's creases stand far above its noise and want the
      // narrow range that keeps them; the scan's features are no larger than
      // its noise and want wider kernels (docs/reproduction.md, Figure 8).
      Make("fig8_bilateral_fandisk", "Figure 8", noise, none, kFandisk,
           kFandisk, Fixing::kNone, Denoise(2, 1)),
      Make("fig8_bilateral_bunny", "Figure 8", noise, none, kBunny, kSmallBunny,
           Fixing::kNone, Denoise(3, 3)),
  };
}

// Every experiment in the order of the paper's figures, with its settings.
std::vector<Experiment> Experiments() {
  std::vector<Experiment> list = Table1();
  std::vector<Experiment> others = OtherFigures();
  // Figure 4 after Figure 2's rows, then Figure 5 and the rest, as listed.
  list.insert(list.begin() + 6, others.begin(), others.begin() + 2);
  list.insert(list.end(), others.begin() + 2, others.end());
  for (Experiment& x : list) {
    if (x.name == "fig4_conformal") x.metric = MetricTerm::kConformal;
    if (x.name == "fig4_isometric") x.metric = MetricTerm::kIsometric;
    if (x.name == "fig7_one_sided_clamp") x.k2_histogram = true;
    // The bunny's cross-scale smoothing asks for thinner triangles than the
    // sliver wall allows; at the default barrier its steps ran into the
    // wall and stopped the evolution (σ 0.818), a 10× barrier keeps them off
    // it (docs/reproduction.md).
    if (x.name == "fig5_cross_scale") x.angle_barrier_weight = 10000;
    if (x.name.rfind("fig8_", 0) == 0) {
      x.noise = FLAGS_noise;
      x.initial_trust_radius = 10;
      // and never a larger one: in one solve the radius would otherwise
      // grow over the evolution (fandisk: a mean normal error of 8.80°
      // against 6.55° with the ceiling at 10).
      x.max_trust_radius = 10;
      // Denoising reads the curvatures by the normal-eigenvector rule: on
      // noisy scans it removes more of the noise than the tangent-plane
      // rule (docs/reproduction.md, Figure 8).
      x.rule = PrincipalRule::kNormalEigenvector;
      // Without the hinge barrier: on the noisy fandisk it holds the noise's
      // sharp bends and leaves a mean normal error of 6.66° against 6.39°.
      x.hinge_barrier_weight = 0;
      // The library's σ-gain stop, not this program's longer one: further
      // on, the evolution fits the filtered (still noisy) targets closer
      // and moves away from the clean shape (fandisk: a mean normal error
      // of 5.62° at 1e-3 against 6.55° at 1e-4).
      x.min_sigma_gain = ReconstructionOptions{}.min_sigma_gain;
    }
    if (x.mesh ==
        kFandisk) {  // the machine part's faces and fillets at an angle
      x.azimuth = 40;
      x.elevation = 25;
    }
    if (x.mesh == kTerrain) x.elevation = 35;  // from above the flanks
    if (x.name.rfind("fig6_multi_scale", 0) == 0 ||
        x.name == "fig6_single_scale")
      x.close_up = FramePeak;
    if (x.name.rfind("fig6_multi_scale", 0) == 0)
      x.reduced_outer_iterations = 30;
  }
  return list;
}

// "cgal:NAME" is a file of the libcgal-demo folder; "generated:hemisphere"
// the unit hemisphere of 24 rings, "generated:mountain" and
// "generated:small_mountain" the mountain range sampled on grids of 100²
// and 40² squares (y up), "generated:small_bunny" bunny00 decimated to
// 3,500 vertices (the reduced stand-in for bunny00).
Mesh MakeMesh(const std::string& kind, const std::string& name) {
  if (kind == "cgal") return ReadMesh(FLAGS_cgal_meshes + "/" + name);
  if (name == "hemisphere") return Hemisphere(24, 1).mesh;
  if (name == "small_bunny")
    return Decimate(ReadMesh(FLAGS_cgal_meshes + "/bunny00.off"), 3500);
  Mesh mesh =
      HeightField(MountainRange(), 1, name == "mountain" ? 100 : 40).mesh;
  for (int v = 0; v < mesh.num_vertices();
       ++v) {  // z up → y up, a rotation (orientation kept)
    const Eigen::Vector3d p = mesh.vertex(v);
    mesh.positions[3 * v + 1] = p.z();
    mesh.positions[3 * v + 2] = -p.y();
  }
  return mesh;
}

// The libcgal-demo files an experiment reads, checked before any work.
void RequireMeshFiles(const Experiment& x) {
  const std::string spec = FLAGS_reduced ? x.reduced_mesh : x.mesh;
  const std::string file = spec == "generated:small_bunny" ? "bunny00.off"
                           : spec.rfind("cgal:", 0) == 0   ? spec.substr(5)
                                                           : "";
  if (file.empty()) return;
  const std::string path = FLAGS_cgal_meshes + "/" + file;
  if (::access(path.c_str(), R_OK) != 0)
    throw IoError(path,
                  "missing: the libcgal-demo meshes come with Debian's package "
                  "libcgal-demo, unpacked "
                  "when cdsp is configured (scripts/setup.sh installs it and "
                  "configures again)");
}

// Each mesh is made once per run (several experiments share one).
Mesh MeshFromSpec(const std::string& spec, std::string* name) {
  static std::map<std::string, Mesh> made;
  const std::size_t colon = spec.find(':');
  *name = spec.substr(colon + 1);
  auto found = made.find(spec);
  if (found == made.end())
    found = made.emplace(spec, MakeMesh(spec.substr(0, colon), *name)).first;
  return found->second;
}

std::vector<bool> Fixed(const Mesh& mesh, const MeshTopology& topology,
                        Fixing fixing) {
  VertexSelection selection;
  selection.boundary = fixing == Fixing::kBoundary;
  if (fixing == Fixing::kLowest5Percent) selection.lowest_percent = 5;
  return SelectVertices(mesh, topology, selection);
}

std::string Fixed3(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

struct Outcome {
  ReconstructionReport report;
  double area_ratio = 0;  // the result's area over the input's
  int vertices = 0;
  std::string mesh;
  // Denoising: each method's error against the clean mesh, distances in
  // mean edge lengths.
  std::vector<std::pair<std::string, ShapeError>> errors;
};

// The flags' solver options with the experiment's own settings.
ReconstructionOptions ExperimentOptions(const Experiment& x) {
  ReconstructionOptions options = program::SolverOptionsFromFlags();
  if (x.metric) options.metric = *x.metric;
  if (x.rule) options.principal_rule = *x.rule;
  if (x.initial_trust_radius)
    options.initial_trust_radius = *x.initial_trust_radius;
  if (x.angle_barrier_weight)
    options.angle_barrier_weight = *x.angle_barrier_weight;
  if (x.hinge_barrier_weight)
    options.hinge_barrier_weight = *x.hinge_barrier_weight;
  if (x.min_sigma_gain) options.min_sigma_gain = *x.min_sigma_gain;
  if (x.max_trust_radius) options.max_trust_radius = *x.max_trust_radius;
  if (FLAGS_reduced) {  // short solves of at most 8 LM iterations each
    options.max_outer_iterations = x.reduced_outer_iterations;
    options.max_lm_iterations = 8;
  }
  return options;
}

// Figure 8: each method's error against the clean mesh (distances in mean
// edge lengths), and their shapes as extra panels around ours.
void CompareDenoising(const Mesh& original, const Mesh& noisy,
                      const ReconstructionResult& result,
                      const MeshTopology& topology, double edge_length,
                      Outcome& o, std::vector<Mesh>& baselines,
                      std::vector<FigurePanel>& panels) {
  baselines = {OpenMeshLaplaceSmoothing(noisy, 10),
               TaubinSmoothing(noisy, topology, 10)};
  for (const auto& [method, shape] :
       {std::pair<const char*, const Mesh*>{"noisy", &noisy},
        {"bilateral", &result.mesh},
        {"laplacian", &baselines[0]},
        {"taubin", &baselines[1]}}) {
    ShapeError error = CompareToReference(*shape, original);
    error.rms_distance /= edge_length;
    o.errors.emplace_back(method, error);
  }
  panels[0].label = "noisy";
  panels[1].label = "bilateral";
  panels.insert(panels.begin(), {"clean", "clean", &original, {}, {}});
  panels.insert(panels.begin() + 3,
                {{"laplacian", "Laplacian", &baselines[0], {}, {}},
                 {"taubin", "Taubin", &baselines[1], {}, {}}});
}

// Figure 7: κ2 before and after at the smallest scale, log counts.
FileContent K2Histogram(const Experiment& x, const Setup& s,
                        const Mesh& result) {
  HistogramOptions histogram;
  histogram.log_counts = true;
  histogram.title = x.name + ": κ2 before and after";
  histogram.value_label = "κ2";
  const std::vector<double> k2_after =
      ComputeCurvatureField(result, s.topology,
                            BuildRegions(s.mesh, s.topology, 0), s.rule)
          .k2;
  return {FLAGS_out + "/" + x.name + "_k2_histogram.svg",
          HistogramSvg({{"before", s.before.k2, "#1f77b4"},
                        {"after", k2_after, "#d62728"}},
                       histogram)};
}

// The strip and its pictures at the coarsest target scale (the edited one),
// on one color range, with Figure 8's comparison when there is noise.
void AddPictures(const Experiment& x, const Setup& s, const Mesh& original,
                 const MultiScaleTargets& targets,
                 const ReconstructionResult& result, double edge_length,
                 Outcome& o, std::vector<FileContent>& files) {
  const RegionSet regions =
      BuildRegions(s.mesh, s.topology, targets.back().radius, s.reach);
  const CurvatureField before =
      ComputeCurvatureField(s.mesh, s.topology, regions, s.rule);
  const CurvatureField after =
      ComputeCurvatureField(result.mesh, s.topology, regions, s.rule);
  std::vector<FigurePanel> panels =
      EditPanels(s.mesh, result.mesh, MeanCurvatures(before.k1, before.k2),
                 TargetMeanCurvatures(targets.back(), before),
                 MeanCurvatures(after.k1, after.k2));
  MarkResultVertices(result.report.flagged_vertices, panels);
  std::vector<Mesh> baselines;
  if (x.noise > 0)
    CompareDenoising(original, s.mesh, result, s.topology, edge_length, o,
                     baselines, panels);
  FigureOptions figure;
  figure.view.width = figure.view.height = 360;
  figure.view.azimuth_degrees = x.azimuth;
  figure.view.elevation_degrees = x.elevation;
  if (x.close_up) x.close_up(s.mesh, figure.view);
  figure.panel_size = FLAGS_strip_size;
  figure.title = x.name + " (" + x.figure + "): " + x.description + ", σ " +
                 Fixed3(result.report.sigma);
  const std::vector<FileContent> pictures =
      FigureFiles(panels, figure, FLAGS_out + "/" + x.name + "_", false);
  files.insert(files.end(), pictures.begin(), pictures.end());
}

// NAME.html: the experiment's viewer page at its edited (coarsest) scale.
FileContent ViewerPageFile(const Experiment& x, const Mesh& mesh,
                           const ReconstructionResult& result,
                           const std::vector<bool>& fixed,
                           const ReconstructionOptions& options) {
  nlohmann::ordered_json report = {{"name", x.name},
                                   {"figure", x.figure},
                                   {"edit", x.description},
                                   {"paper_sigma", x.paper_sigma}};
  report.update(ReportToJson(result.report));
  const std::string title = x.name + " (" + x.figure + "): " + x.description +
                            ", σ " + Fixed3(result.report.sigma);
  ViewerPage page =
      EditViewerPage(title, mesh, result.mesh, &result.targets.back(), fixed,
                     {}, result.report.flagged_vertices, options, report);
  page.azimuth_degrees = x.azimuth;
  page.elevation_degrees = x.elevation;
  return {FLAGS_out + "/" + x.name + ".html", ViewerHtml(page)};
}

// index.html: every experiment run, linking its page and strip.
FileContent IndexFile(const std::vector<const Experiment*>& run,
                      const std::vector<Outcome>& outcomes) {
  std::vector<IndexEntry> entries;
  for (std::size_t i = 0; i < run.size(); ++i) {
    const Experiment& x = *run[i];
    IndexEntry entry{x.name + " (" + x.figure + ")",
                     x.description,
                     x.name + ".html",
                     x.name + "_strip.png",
                     {}};
    entry.figures = {
        {"σ", Fixed3(outcomes[i].report.sigma)},
        {"paper σ", std::isfinite(x.paper_sigma) ? Fixed3(x.paper_sigma)
                                                 : std::string("–")},
        {"vertices", std::to_string(outcomes[i].vertices)}};
    entries.push_back(std::move(entry));
  }
  return {FLAGS_out + "/index.html",
          IndexHtml("cdsp: the paper's experiments", entries)};
}

Outcome Run(const Experiment& x, std::vector<FileContent>& files) {
  std::string mesh_name;
  const Mesh original =
      MeshFromSpec(FLAGS_reduced ? x.reduced_mesh : x.mesh, &mesh_name);
  const MeshTopology topology = BuildTopology(original);
  const MeshStatistics statistics = ComputeMeshStatistics(original);
  Mesh mesh = original;
  if (x.noise > 0) {
    const CurvatureField clean = ComputeCurvatureField(
        original, topology, BuildRegions(original, topology, 0));
    mesh =
        AddNormalNoise(original, clean.normal,
                       x.noise * statistics.edge_length_mean, FLAGS_noise_seed);
  }
  ReconstructionOptions options = ExperimentOptions(x);
  const PrincipalRule rule = options.principal_rule;
  const CurvatureField before = ComputeCurvatureField(
      mesh, topology, BuildRegions(mesh, topology, 0), rule);
  const Setup setup{mesh,
                    topology,
                    AverageOneRingRadius(mesh, topology),
                    0.5 * statistics.bounding_box_diagonal,
                    before,
                    rule,
                    options.region_reach};
  const MultiScaleTargets targets = x.targets(setup);
  const std::vector<bool> fixed = Fixed(mesh, topology, x.fixing);

  options.interrupted = [] { return program::interrupts::Interrupted(); };
  options.progress = program::PrintProgress;
  std::printf("%s: %s, %d vertices\n", x.name.c_str(), mesh_name.c_str(),
              mesh.num_vertices());
  const ReconstructionResult result =
      Reconstruct(mesh, targets, fixed, options);
  if (result.report.interrupted) return {};  // the caller stops

  Outcome o;
  AddPictures(x, setup, original, result.targets, result,
              statistics.edge_length_mean, o, files);
  if (x.k2_histogram) files.push_back(K2Histogram(x, setup, result.mesh));
  if (FLAGS_html)
    files.push_back(ViewerPageFile(x, mesh, result, fixed, options));
  const std::string ply = FLAGS_out + "/" + x.name + ".ply";
  files.push_back({ply, MeshFileContent(ply, result.mesh)});
  o.report = result.report;
  o.area_ratio = ComputeMeshStatistics(result.mesh).total_area /
                 ComputeMeshStatistics(mesh).total_area;
  o.vertices = mesh.num_vertices();
  o.mesh = mesh_name;
  return o;
}

// The experiment, its result and the solver's report (solver/report_json.h).
nlohmann::ordered_json ExperimentJson(const Experiment& x, const Outcome& o) {
  nlohmann::ordered_json j = {{"name", x.name},
                              {"figure", x.figure},
                              {"edit", x.description},
                              {"mesh", o.mesh},
                              {"vertices", o.vertices},
                              {"paper_sigma", x.paper_sigma},
                              {"area_ratio", o.area_ratio}};
  if (!o.errors.empty()) {
    j["noise_mean_edge_lengths"] = x.noise;
    nlohmann::ordered_json& against = j["against_clean"];
    for (const auto& [method, error] : o.errors)
      against[method] = {
          {"rms_distance_mean_edge_lengths", error.rms_distance},
          {"mean_normal_error_degrees", error.mean_normal_degrees},
          {"p95_normal_error_degrees", error.p95_normal_degrees}};
  }
  j.update(ReportToJson(o.report));
  return j;
}

// The experiments --only names (all when it is empty), each checked.
std::vector<const Experiment*> Selected(
    const std::vector<Experiment>& experiments) {
  std::vector<std::string> only;
  std::stringstream names(FLAGS_only);
  for (std::string name; std::getline(names, name, ',');) only.push_back(name);
  for (const std::string& name : only) {
    bool known = false;
    for (const Experiment& x : experiments) known = known || x.name == name;
    if (!known)
      throw InvalidInputError("--only: no experiment '" + name +
                              "' (see --list)");
  }
  std::vector<const Experiment*> selected;
  for (const Experiment& x : experiments)
    if (only.empty() ||
        std::find(only.begin(), only.end(), x.name) != only.end())
      selected.push_back(&x);
  for (const Experiment* x : selected) RequireMeshFiles(*x);
  return selected;
}

// The table printed at the end: one row per experiment, then Figure 8's
// errors against the clean mesh.
struct Tables {
  std::string results =
      Row("%-22s %-14s %8s %8s %8s %8s %6s %8s %6s %9s %8s %9s %8s\n",
          "experiment", "mesh", "vertices", "sigma", "bound", "paper", "LM",
          "rejected", "guard", "min angle", "contrast", "roughness", "seconds");
  std::string denoising;

  template <typename... Values>
  static std::string Row(const char* format, Values... values) {
    char row[256];
    std::snprintf(row, sizeof row, format, values...);
    return row;
  }

  void Add(const Experiment& x, const Outcome& o) {
    char paper[16] = "-";
    if (std::isfinite(x.paper_sigma))
      std::snprintf(paper, sizeof paper, "%.3f", x.paper_sigma);
    const ReconstructionReport& r = o.report;
    results +=
        Row("%-22s %-14s %8d %8.3f %8.3f %8s %6d %8d %6d %9.2f %8.1f %9.1f "
            "%8.1f\n",
            x.name.c_str(), o.mesh.c_str(), o.vertices, r.sigma, r.sigma_bound,
            paper, r.lm_iterations, r.rejected_lm_steps, r.rejected_by_guard,
            r.smallest_angle_degrees, r.max_stretch_contrast,
            r.max_displacement_roughness, r.total_seconds);
    for (const auto& [method, error] : o.errors)
      denoising += Row("%-22s %-10s %12.3f %14.2f %13.2f\n", x.name.c_str(),
                       method.c_str(), error.rms_distance,
                       error.mean_normal_degrees, error.p95_normal_degrees);
  }

  void Print() const {
    std::printf("\n%s", results.c_str());
    if (denoising.empty()) return;
    std::printf(
        "\nagainst the clean mesh (distances in mean edge lengths):\n%-22s "
        "%-10s %12s %14s %13s\n%s",
        "experiment", "method", "RMS distance", "normal mean °", "normal p95 °",
        denoising.c_str());
  }
};

int Reproduce() {
  const std::vector<Experiment> experiments = Experiments();
  if (FLAGS_list) {
    for (const Experiment& x : experiments)
      std::printf("%-22s %-18s %s\n", x.name.c_str(), x.figure.c_str(),
                  x.description.c_str());
    return program::kExitOk;
  }
  if (FLAGS_out.empty()) {
    std::fprintf(stderr, "cdsp_reproduce: error: --out=DIR is required\n");
    return program::kExitUsage;
  }
  if (!(FLAGS_noise > 0 && std::isfinite(FLAGS_noise)))
    throw InvalidInputError(
        "--noise must be a positive number of mean edge lengths");
  if (FLAGS_strip_size < 16 || FLAGS_strip_size > 2048)
    throw InvalidInputError("--strip_size must be between 16 and 2048 pixels");
  RequireWritableFolder(FLAGS_out);
  nlohmann::ordered_json summary = {{"reduced", FLAGS_reduced},
                                    {"experiments", nlohmann::json::array()}};
  std::vector<FileContent> files;
  Tables tables;
  const std::vector<const Experiment*> run = Selected(experiments);
  std::vector<Outcome> outcomes;
  for (const Experiment* x : run) {
    const Outcome o = Run(*x, files);
    if (program::interrupts::Interrupted()) {
      std::fprintf(stderr, "cdsp_reproduce: stopped in %s; nothing written\n",
                   x->name.c_str());
      return program::interrupts::ExitCode();
    }
    tables.Add(*x, o);
    summary["experiments"].push_back(ExperimentJson(*x, o));
    outcomes.push_back(o);
  }
  if (FLAGS_html) files.push_back(IndexFile(run, outcomes));
  files.push_back({FLAGS_out + "/summary.json", summary.dump() + "\n"});
  program::WriteOutputs(files);
  tables.Print();
  std::printf("wrote %zu files to %s\n", files.size(), FLAGS_out.c_str());
  return program::kExitOk;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  cdsp::program::UsePassiveOpenMpWaiting(argv);
  // The paper runs the metric evolution to convergence: longer than the
  // library's default stop, with the metric weight's continuation where it
  // crawls (docs/reproduction.md, "Solver settings").
  gflags::SetCommandLineOptionWithMode("max_outer_iterations", "400",
                                       gflags::SET_FLAGS_DEFAULT);
  gflags::SetCommandLineOptionWithMode("min_sigma_gain", "1e-4",
                                       gflags::SET_FLAGS_DEFAULT);
  gflags::SetCommandLineOptionWithMode("metric_continuation_floor", "0.03",
                                       gflags::SET_FLAGS_DEFAULT);
  cdsp::program::ParseCommandLine(
      "Runs the paper's experiments and compares σ with its values.\n"
      "Usage: cdsp_reproduce --out=DIR [--only=NAME,...] [--reduced] [--list]",
      &argc, &argv);
  cdsp::program::interrupts::Install("cdsp_reproduce", 1.5);
  return cdsp::program::RunProgram("cdsp_reproduce", cdsp::Reproduce);
}
