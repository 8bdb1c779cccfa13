// cdsp_bench: the reconstruction benchmark harness.
//
// Runs (mesh, edit) cases and reports, per case: size of the problem, LM
// iterations, where the time goes, σ, peak memory, the analytic Jacobian's
// speed-up over numeric differentiation, and the distance to the linear
// algebra floor: one bare CHOLMOD supernodal factorization of the final
// normal matrix JᵀJ + μD. See docs/benchmarks.md.
//
// Every run is a child process (this program started again with
// --run_case), so that its peak RSS is its own and OpenMP reads the wait
// policy from its environment at start-up.

#include <ceres/ceres.h>
#include <cholmod.h>
#include <gflags/gflags.h>
#include <glog/logging.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/core/vertex_selection.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/file_access.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_statistics.h"
#include "cdsp/openmesh/openmesh_conversion.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/report_json.h"
#include "cli/solver_flags.h"

DEFINE_string(case, "suite",
              "What to run: demo (the README's command), scaling (icospheres), "
              "ladder (three figures at four resolutions), suite (everything "
              "but the ladder), "
              "or a comma-separated list of case names (--list shows them).");
DEFINE_bool(list, false, "List the cases and exit.");
DEFINE_string(plot, "",
              "Write an SVG of time per LM iteration and peak memory against "
              "vertices to this file.");
DEFINE_string(plot_from, "",
              "Instead of running cases, read the rows of these "
              "comma-separated --json files and print and plot them together "
              "(runs of one size each, for instance).");
DEFINE_string(json, "",
              "Write the results as a JSON list of case objects to this file.");
DEFINE_string(
    numeric, "small",
    "Numeric-Jacobian solves beside the analytic ones: all, small (cases up to "
    "--numeric_max_vertices), none.");
DEFINE_int32(
    numeric_max_vertices, 50000,
    "Largest case solved with numeric Jacobians under --numeric=small.");
DEFINE_int32(repetitions, 1,
             "Solves per case and Jacobian mode; the tables show medians.");
DEFINE_string(
    omp_wait_policy, "passive",
    "OMP_WAIT_POLICY of the solves (passive, active, or empty: unset).");
DEFINE_bool(floor, true,
            "Time the bare factorizations of the final normal matrix.");
DEFINE_int32(floor_alternatives_max_vertices, 100000,
             "Largest case whose floor is also timed with CHOLMOD's AMD and "
             "METIS orderings.");
DEFINE_string(input_mesh, "",
              "Write each case's input mesh to this file (.off, .obj, .ply; "
              "with one case), to edit or look at it elsewhere.");
DEFINE_string(result_mesh, "",
              "Write each case's result mesh (the analytic solve's) to this "
              "file (with one case), to look at it.");
DEFINE_string(
    run_case, "",
    "(internal) run this one case in this process and print its JSON.");

namespace cdsp {
namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::ordered_json;

std::vector<std::string> g_arguments;  // this program's command line

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// ---------------------------------------------------------------------------
// Cases

struct CaseInput {
  Mesh mesh;
  MultiScaleTargets targets;
  std::vector<bool> fixed;
};

struct Case {
  std::string name;
  std::string description;
  std::function<CaseInput()> make;
  bool in_scaling = false;
  bool in_ladder = false;  // --case=ladder, not the suite
};

TargetField SmallestScaleTargets(const Mesh& mesh) {
  const MeshTopology topology = BuildTopology(mesh);
  const RegionSet regions = BuildRegions(mesh, topology, 0);
  return TargetsFromField(
      ComputeCurvatureField(mesh, topology, regions,
                            program::SolverOptionsFromFlags().principal_rule));
}

// Both curvatures clamped to [5th percentile of κ2, 95th percentile of κ1]:
// a smallest-scale edit that touches every part of any mesh.
CaseInput PercentileClamp(Mesh mesh) {
  CaseInput p;
  TargetField t = SmallestScaleTargets(mesh);
  ClampCurvature(t, Percentile(t.k2, 5), Percentile(t.k1, 95));
  p.fixed.assign(mesh.num_vertices(), false);
  p.targets = {std::move(t)};
  p.mesh = std::move(mesh);
  return p;
}

// Both curvatures scaled by `factor`, nothing fixed.
CaseInput ScaledCurvatures(Mesh mesh, double factor) {
  CaseInput p;
  TargetField t = SmallestScaleTargets(mesh);
  ScaleCurvature(t, factor);
  p.fixed.assign(mesh.num_vertices(), false);
  p.targets = {std::move(t)};
  p.mesh = std::move(mesh);
  return p;
}

// libcgal-demo meshes after √3 subdivisions (OpenMesh), each clamped to its
// own [p5(κ2), p95(κ1)]: the large cases and the resolution ladder.
void AddSubdividedCases(const std::string& cgal, std::vector<Case>& cases) {
  const auto subdivided = [&](const std::string& name, const std::string& file,
                              int steps, const std::string& description,
                              bool ladder) {
    cases.push_back({name, description + ", clamp to [p5(κ2), p95(κ1)]",
                     [path = cgal + "/" + file, steps] {
                       return PercentileClamp(
                           Sqrt3Subdivide(ReadMesh(path), steps));
                     },
                     false, ladder});
  };
  subdivided("refined_elephant_sqrt3", "refined_elephant.off", 1,
             "refined_elephant after one √3 subdivision (133k vertices)",
             false);
  subdivided("bunny00_sqrt3x2", "bunny00.off", 2,
             "bunny00 after two √3 subdivisions", false);
  // The resolution ladder (docs/solver.md, "The ladder"): three figures,
  // each at about 40k, 130k, 400k and 1.1 M vertices.
  const struct {
    const char* name;
    int first_step;
  } ladder[] = {{"homer", 2}, {"bear", 1}, {"dino", 2}};
  for (const auto& figure : ladder)
    for (int steps = figure.first_step; steps < figure.first_step + 4;
         ++steps)
      subdivided(std::string(figure.name) + "_sqrt3x" + std::to_string(steps),
                 std::string(figure.name) + ".off", steps,
                 std::string(figure.name) + " after " + std::to_string(steps) +
                     " √3 subdivisions",
                 true);
  // Above a million vertices: one level does not fit this machine's
  // memory; run it with --levels=0 (docs/solver.md, "Levels").
  subdivided("bunny00_sqrt3x3", "bunny00.off", 3,
             "bunny00 after three √3 subdivisions (1.02 M vertices)", false);
}

std::vector<Case> AllCases() {
  const std::string cgal = CDSP_CGAL_MESH_DIR;
  std::vector<Case> cases;
  cases.push_back(
      {"demo",
       "bunny00, clamp [-54, 88], base (y < -0.48) fixed: the README's command",
       [cgal] {
         CaseInput p;
         p.mesh = ReadMesh(cgal + "/bunny00.off");
         TargetField t = SmallestScaleTargets(p.mesh);
         ClampCurvature(t, -54, 88);
         p.targets = {std::move(t)};
         VertexSelection base;  // cdsp_edit's --fix_below=y:-0.48
         ParseBelow("y:-0.48", "the demo's base", base);
         p.fixed = SelectVertices(p.mesh, BuildTopology(p.mesh), base);
         return p;
       }});
  for (int level = 4; level <= 7; ++level) {
    const int vertices = 10 * (1 << (2 * level)) + 2;
    cases.push_back(
        {"icosphere_" + std::to_string(vertices),
         "unit icosphere, " + std::to_string(level) +
             " subdivisions, κ → 0.8 κ",
         [level] { return ScaledCurvatures(Icosphere(level, 1).mesh, 0.8); },
         true});
  }
  const auto clamp_case = [&](const std::string& name,
                              const std::string& path) {
    cases.push_back(
        {name,
         path.substr(path.rfind('/') + 1) + ", clamp to [p5(κ2), p95(κ1)]",
         [path] { return PercentileClamp(ReadMesh(path)); }});
  };
  clamp_case("bunny00", cgal + "/bunny00.off");
  clamp_case("armadillo", cgal + "/armadillo.off");
  clamp_case("refined_elephant", cgal + "/refined_elephant.off");
  // Scans with slivers in the input: κ × 0.5, which a good mesh meets with
  // σ 0.97–1.00, with the defaults (docs/solver.md, "Triangles").
  const auto halved_case = [&](const std::string& name,
                               const std::string& file) {
    cases.push_back({name, file + ", κ × 0.5 (a scan with slivers)",
                     [path = cgal + "/" + file] {
                       return ScaledCurvatures(ReadMesh(path), 0.5);
                     }});
  };
  halved_case("dragon_halved", "ChineseDragon-10kv.off");
  halved_case("mannequin_halved", "mannequin-devil.off");
  AddSubdividedCases(cgal, cases);
  return cases;
}

// ---------------------------------------------------------------------------
// The floor: bare CHOLMOD factorizations of JᵀJ + μD

struct FactorTiming {
  double seconds = 0;   // median of three numeric factorizations
  double nonzeros = 0;  // of L
  double flops = 0;
};

struct SolvedSystem {
  ceres::CRSMatrix jacobian;
  std::vector<int>
      positions;  // elimination position per free vertex (empty: none given)
  double radius = 0;
};

class CholmodFloor {
 public:
  explicit CholmodFloor(const SolvedSystem& system) {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    const ceres::CRSMatrix& j = system.jacobian;
    Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>>
        jacobian(j.num_rows, j.num_cols, static_cast<int>(j.values.size()),
                 j.rows.data(), j.cols.data(), j.values.data());
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> normal =
        jacobian.transpose() * jacobian;
    for (int k = 0; k < normal.cols(); ++k) {
      // Levenberg–Marquardt's damping, as Ceres applies it.
      const double d = std::clamp(normal.coeff(k, k), 1e-6, 1e32);
      normal.coeffRef(k, k) += d / system.radius;
    }
    upper_ = normal.triangularView<Eigen::Upper>();
    upper_.makeCompressed();
    matrix_.nrow = matrix_.ncol = upper_.rows();
    matrix_.nzmax = upper_.nonZeros();
    matrix_.p = upper_.outerIndexPtr();
    matrix_.i = upper_.innerIndexPtr();
    matrix_.nz = nullptr;
    matrix_.x = upper_.valuePtr();
    matrix_.z = nullptr;
    matrix_.stype = 1;
    matrix_.itype = CHOLMOD_INT;
    matrix_.xtype = CHOLMOD_REAL;
    matrix_.dtype = CHOLMOD_DOUBLE;
    matrix_.sorted = 1;
    matrix_.packed = 1;
  }
  ~CholmodFloor() { cholmod_finish(&common_); }
  CholmodFloor(const CholmodFloor&) = delete;
  CholmodFloor& operator=(const CholmodFloor&) = delete;

  // With the vertices eliminated in `positions` order (three unknowns each).
  FactorTiming Given(const std::vector<int>& positions) {
    std::vector<int> perm(3 * positions.size());
    for (std::size_t k = 0; k < positions.size(); ++k)
      for (int c = 0; c < 3; ++c)
        perm[3 * positions[k] + c] = static_cast<int>(3 * k + c);
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_GIVEN;
    return Factorize(perm.data());
  }
  // With CHOLMOD's own ordering method (CHOLMOD_AMD, CHOLMOD_METIS, ...).
  FactorTiming Method(int ordering) {
    common_.nmethods = 1;
    common_.method[0].ordering = ordering;
    return Factorize(nullptr);
  }

 private:
  FactorTiming Factorize(int* perm) {
    cholmod_factor* factor =
        cholmod_analyze_p(&matrix_, perm, nullptr, 0, &common_);
    FactorTiming timing;
    timing.nonzeros = common_.lnz;
    timing.flops = common_.fl;
    // A first factorization allocates the factor (Ceres keeps it between
    // iterations), so it does not count; then the median of three, or of
    // one when it is long.
    cholmod_factorize(&matrix_, factor, &common_);
    std::vector<double> seconds;
    for (int run = 0; run < 3; ++run) {
      const Clock::time_point start = Clock::now();
      cholmod_factorize(&matrix_, factor, &common_);
      seconds.push_back(Seconds(start));
      if (seconds.back() > 10) break;
    }
    timing.seconds = Percentile(seconds, 50);
    if (common_.status != CHOLMOD_OK) timing.seconds = std::nan("");
    cholmod_free_factor(&factor, &common_);
    return timing;
  }

  cholmod_common common_;
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> upper_;
  cholmod_sparse matrix_{};
};

// ---------------------------------------------------------------------------
// One run (child process)

json RunCase(const Case& c) {
  const Clock::time_point start = Clock::now();
  CaseInput p = c.make();
  const double setup_seconds = Seconds(start);
  ReconstructionOptions options = program::SolverOptionsFromFlags();
  options.progress = [](const ProgressEvent& e) {
    if (e.outer)
      std::fprintf(stderr,
                   "  level %d/%d (%d vertices) outer %d: σ %.4f (%.1f s)\n",
                   e.level + 1, e.levels, e.level_vertices,
                   e.outer_iteration + 1, e.sigma, e.seconds);
  };
  SolvedSystem system;
  const bool floor = FLAGS_floor && options.jacobian == JacobianMode::kAnalytic;
  if (floor) {
    // The first solve's system: every solve has the same sparsity, so the
    // same factorization cost, and capturing J once keeps the capture (0.7 s
    // on the demo) out of all but one solve's time.
    options.inspect_solve = [&system](const SolveInspection& inspection) {
      if (inspection.outer_iteration > 0) return;
      ceres::Problem::EvaluateOptions evaluate;
      evaluate.parameter_blocks = inspection.free_blocks;
      inspection.problem->Evaluate(evaluate, nullptr, nullptr, nullptr,
                                   &system.jacobian);
      system.positions = inspection.elimination_positions;
      system.radius = inspection.trust_region_radius;
    };
  }
  if (!FLAGS_input_mesh.empty()) WriteMesh(FLAGS_input_mesh, p.mesh);
  const ReconstructionResult result =
      Reconstruct(p.mesh, p.targets, p.fixed, options);
  if (!FLAGS_result_mesh.empty() && options.jacobian == JacobianMode::kAnalytic)
    WriteMesh(FLAGS_result_mesh, result.mesh);
  const ReconstructionReport& r = result.report;
  json row;
  row["case"] = c.name;
  row["jacobian"] = NameOf(options.jacobian);
  row["ordering"] = NameOf(options.ordering);
  row["max_lm_iterations"] = options.max_lm_iterations;
  row["max_lm_steps"] = options.max_lm_steps;
  row["max_outer_iterations"] = options.max_outer_iterations;
  row["vertices"] = p.mesh.num_vertices();
  row["input_smallest_angle_degrees"] =
      ComputeMeshStatistics(p.mesh).min_angle_degrees;
  row["setup_seconds"] = setup_seconds;
  row["lm_iteration_seconds"] =
      r.minimizer_seconds / std::max(1, r.lm_iterations);
  row.update(ReportToJson(r));
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  row["peak_rss_mb"] =
      usage.ru_maxrss / 1024.0;  // before the floor's own matrices
  if (floor && system.radius > 0) {
    CholmodFloor cholmod(system);
    // The solver's order: ours, or Ceres' minimum degree (CHOLMOD's AMD
    // stands in for it).
    const FactorTiming solver = system.positions.empty()
                                    ? cholmod.Method(CHOLMOD_AMD)
                                    : cholmod.Given(system.positions);
    row["factorization_seconds"] = solver.seconds;
    // The demo's speed target is counted in these: the whole
    // reconstruction's time over one bare factorization.
    row["floor_seconds"] = solver.seconds;
    row["total_in_factorizations"] = r.total_seconds / solver.seconds;
    row["factor_nonzeros"] = solver.nonzeros;
    row["factor_flops"] = solver.flops;
    if (p.mesh.num_vertices() <= FLAGS_floor_alternatives_max_vertices) {
      const FactorTiming amd = cholmod.Method(CHOLMOD_AMD);
      const FactorTiming metis = cholmod.Method(CHOLMOD_METIS);
      row["factorization_seconds_amd"] = amd.seconds;
      row["factor_nonzeros_amd"] = amd.nonzeros;
      row["factorization_seconds_metis"] = metis.seconds;
      row["factor_nonzeros_metis"] = metis.nonzeros;
    }
    row["floor_ratio"] =
        row["lm_iteration_seconds"].get<double>() / solver.seconds;
  }
  return row;
}

// ---------------------------------------------------------------------------
// The driver (parent process)

// Runs one case in a child process and returns its JSON row.
json RunChild(const std::string& name, const std::string& jacobian) {
  int out[2];
  PCHECK(pipe(out) == 0);
  const pid_t pid = fork();
  PCHECK(pid >= 0);
  if (pid == 0) {
    close(out[0]);
    dup2(out[1], STDOUT_FILENO);
    if (FLAGS_omp_wait_policy.empty())
      unsetenv("OMP_WAIT_POLICY");
    else
      setenv("OMP_WAIT_POLICY", FLAGS_omp_wait_policy.c_str(), 1);
    // The same command line, run as one case: later flags win.
    std::vector<std::string> args = g_arguments;
    args.push_back("--run_case=" + name);
    args.push_back("--jacobian=" + jacobian);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    std::perror("cdsp_bench: cannot start a run");
    _exit(127);
  }
  close(out[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t got; (got = read(out[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, got);
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
    json failed;
    failed["case"] = name;
    failed["jacobian"] = jacobian;
    failed["error"] =
        WIFSIGNALED(status)
            ? "killed by signal " + std::to_string(WTERMSIG(status))
            : "exit status " + std::to_string(WEXITSTATUS(status));
    return failed;
  }
  return json::parse(text);
}

// The median of each numeric field over repetitions (integers and lists from
// the first run: they do not change between runs).
json MedianRow(const std::vector<json>& runs) {
  json row = runs.front();
  if (runs.size() == 1 || row.contains("error")) return row;
  for (auto& [key, value] : row.items()) {
    if (!value.is_number_float()) continue;
    std::vector<double> values;
    for (const json& run : runs)
      if (run.contains(key)) values.push_back(run[key].get<double>());
    value = Percentile(values, 50);
  }
  row["repetitions"] = runs.size();
  return row;
}

std::string Fixed(const json& row, const char* key, int digits) {
  if (!row.contains(key) || !row[key].is_number()) return "-";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << row[key].get<double>();
  return out.str();
}

void PrintTable(const std::vector<json>& rows) {
  std::printf(
      "%-18s %8s %8s %10s %5s %8s %8s %8s %8s %8s %8s %6s %7s %7s %7s %6s "
      "%8s\n",
      "case", "vertices", "unknowns", "J nnz", "LM", "jac s", "res s",
      "linear s", "total s", "LM it s", "factor s", "floor×", "total×", "J spd",
      "sigma", "min°", "RSS MB");
  for (const json& row : rows) {
    if (row.contains("error")) {
      std::printf("%-18s %s\n", row["case"].get<std::string>().c_str(),
                  row["error"].get<std::string>().c_str());
      continue;
    }
    std::printf(
        "%-18s %8d %8d %10ld %5d %8s %8s %8s %8s %8s %8s %6s %7s %7s %7s %6s "
        "%8s\n",
        row["case"].get<std::string>().c_str(), row["vertices"].get<int>(),
        row["unknowns"].get<int>(), row["jacobian_nonzeros"].get<long>(),
        row["lm_iterations"].get<int>(),
        Fixed(row, "jacobian_seconds", 2).c_str(),
        Fixed(row, "residual_seconds", 2).c_str(),
        Fixed(row, "linear_solver_seconds", 2).c_str(),
        Fixed(row, "total_seconds", 1).c_str(),
        Fixed(row, "lm_iteration_seconds", 3).c_str(),
        Fixed(row, "factorization_seconds", 3).c_str(),
        Fixed(row, "floor_ratio", 2).c_str(),
        Fixed(row, "total_in_factorizations", 1).c_str(),
        Fixed(row, "jacobian_speedup", 1).c_str(),
        Fixed(row, "sigma", 4).c_str(),
        Fixed(row, "smallest_angle_degrees", 1).c_str(),
        Fixed(row, "peak_rss_mb", 0).c_str());
  }
}

// Least-squares fit of log y = a + b log x: returns the exponent b.
double PowerLawExponent(const std::vector<double>& x,
                        const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  if (n < 2) return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Series {
  std::string label, colour;
  std::vector<double> x, y;
};

// A log-log plot of the series against vertices, with a fitted line each.
std::string LogLogSvg(const std::vector<Series>& series,
                      const std::string& y_label) {
  const double width = 640, height = 420, left = 70, right = 20, top = 20,
               bottom = 50;
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  for (const Series& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  const double lx0 = std::floor(std::log10(x0)),
               lx1 = std::ceil(std::log10(x1));
  const double ly0 = std::floor(std::log10(y0)),
               ly1 = std::ceil(std::log10(y1));
  const auto px = [&](double x) {
    return left + (std::log10(x) - lx0) / (lx1 - lx0) * (width - left - right);
  };
  const auto py = [&](double y) {
    return height - bottom -
           (std::log10(y) - ly0) / (ly1 - ly0) * (height - top - bottom);
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
      << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect "
         "width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (double e = lx0; e <= lx1; ++e)
    svg << "<line x1=\"" << px(std::pow(10, e)) << "\" y1=\"" << top
        << "\" x2=\"" << px(std::pow(10, e)) << "\" y2=\"" << height - bottom
        << "\" stroke=\"#ddd\"/><text x=\"" << px(std::pow(10, e)) << "\" y=\""
        << height - bottom + 16 << "\" text-anchor=\"middle\">1e" << e
        << "</text>\n";
  for (double e = ly0; e <= ly1; ++e)
    svg << "<line x1=\"" << left << "\" y1=\"" << py(std::pow(10, e))
        << "\" x2=\"" << width - right << "\" y2=\"" << py(std::pow(10, e))
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\""
        << py(std::pow(10, e)) + 4 << "\" text-anchor=\"end\">1e" << e
        << "</text>\n";
  svg << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << height - 12
      << "\" text-anchor=\"middle\">vertices</text>\n"
      << "<text transform=\"translate(16," << (top + height - bottom) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << y_label << "</text>\n";
  int legend = 0;
  for (const Series& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i)
      svg << "<circle cx=\"" << px(s.x[i]) << "\" cy=\"" << py(s.y[i])
          << "\" r=\"4\" fill=\"" << s.colour << "\"/>\n";
    const double b = PowerLawExponent(s.x, s.y);
    if (std::isfinite(b)) {
      double a = 0;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        a += std::log(s.y[i]) - b * std::log(s.x[i]);
      a /= s.x.size();
      const double xa = *std::min_element(s.x.begin(), s.x.end()),
                   xb = *std::max_element(s.x.begin(), s.x.end());
      svg << "<line x1=\"" << px(xa) << "\" y1=\""
          << py(std::exp(a + b * std::log(xa))) << "\" x2=\"" << px(xb)
          << "\" y2=\"" << py(std::exp(a + b * std::log(xb))) << "\" stroke=\""
          << s.colour << "\"/>\n";
    }
    char text[160];
    std::snprintf(text, sizeof text, "%s (exponent %.2f)", s.label.c_str(), b);
    svg << "<text x=\"" << left + 10 << "\" y=\"" << top + 16 + 16 * legend++
        << "\" fill=\"" << s.colour << "\">" << text << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

// Prints the exponents of time and memory against vertices and writes the plot.
void ReportScaling(const std::vector<json>& rows) {
  Series lm{"seconds per LM iteration", "#1f77b4", {}, {}},
      factor{"bare factorization, seconds", "#2ca02c", {}, {}},
      solve{"whole solve, seconds", "#9467bd", {}, {}},
      memory{"peak RSS, MB", "#d62728", {}, {}};
  for (const json& row : rows) {
    if (row.contains("error") || row["case"] == "demo") continue;
    const double v = row["vertices"].get<double>();
    // On several levels the LM iterations are of meshes of every size.
    if (!row.contains("levels"))
      lm.x.push_back(v),
          lm.y.push_back(row["lm_iteration_seconds"].get<double>());
    solve.x.push_back(v), solve.y.push_back(row["total_seconds"].get<double>());
    memory.x.push_back(v), memory.y.push_back(row["peak_rss_mb"].get<double>());
    if (row.contains("factorization_seconds"))
      factor.x.push_back(v),
          factor.y.push_back(row["factorization_seconds"].get<double>());
  }
  if (solve.x.size() < 2) return;
  std::printf(
      "\nscaling over %zu cases: time per LM iteration ~ n^%.2f, bare "
      "factorization ~ n^%.2f, whole solve ~ n^%.2f, peak RSS ~ n^%.2f\n",
      solve.x.size(), PowerLawExponent(lm.x, lm.y),
      PowerLawExponent(factor.x, factor.y), PowerLawExponent(solve.x, solve.y),
      PowerLawExponent(memory.x, memory.y));
  std::vector<Series> shown;
  for (const Series* s : {&lm, &factor, &solve, &memory})
    if (!s->x.empty()) shown.push_back(*s);
  if (!FLAGS_plot.empty())
    WriteFileAtomically(FLAGS_plot, LogLogSvg(shown, "seconds / MB"));
}

// The median row of --repetitions runs of one case (stops at a failed run).
json RunRepeated(const std::string& name, const std::string& mode) {
  std::vector<json> runs;
  for (int k = 0; k < FLAGS_repetitions; ++k) {
    std::fprintf(stderr, "%s (%s Jacobians), run %d of %d\n", name.c_str(),
                 mode.c_str(), k + 1, FLAGS_repetitions);
    runs.push_back(RunChild(name, mode));
    if (runs.back().contains("error")) return runs.back();
  }
  return MedianRow(runs);
}

// The cases --case names.
std::vector<Case> Selected(const std::vector<Case>& all) {
  std::vector<Case> chosen;
  const std::string& want = FLAGS_case;
  if (want == "suite" || want == "scaling" || want == "ladder") {
    for (const Case& c : all)
      if (want == "suite" ? !c.in_ladder
                          : (want == "scaling" ? c.in_scaling : c.in_ladder))
        chosen.push_back(c);
    return chosen;
  }
  std::stringstream list(want);
  for (std::string name; std::getline(list, name, ',');) {
    const auto found = std::find_if(
        all.begin(), all.end(), [&](const Case& c) { return c.name == name; });
    if (found == all.end()) {
      std::fprintf(stderr, "cdsp_bench: no case '%s' (--list shows them)\n",
                   name.c_str());
      std::exit(1);
    }
    chosen.push_back(*found);
  }
  return chosen;
}

// --plot_from: prints and plots the rows of earlier --json files.
int PlotFrom(const std::string& list) {
  std::vector<json> rows;
  std::stringstream files(list);
  for (std::string file; std::getline(files, file, ',');) {
    try {
      for (const json& row : json::parse(ReadFileContent(file)))
        rows.push_back(row);
    } catch (const IoError& e) {  // names the file
      std::fprintf(stderr, "cdsp_bench: --plot_from: %s\n", e.what());
      return 1;
    } catch (const std::exception& e) {  // not a --json file
      std::fprintf(stderr, "cdsp_bench: --plot_from: %s: %s\n", file.c_str(),
                   e.what());
      return 1;
    }
  }
  PrintTable(rows);
  ReportScaling(rows);
  return 0;
}

int Main() {
  const std::vector<Case> all = AllCases();
  if (FLAGS_list) {
    for (const Case& c : all)
      std::printf("%-18s %s\n", c.name.c_str(), c.description.c_str());
    return 0;
  }
  if (!FLAGS_plot_from.empty()) return PlotFrom(FLAGS_plot_from);
  if (!FLAGS_run_case.empty()) {
    const auto found = std::find_if(all.begin(), all.end(), [](const Case& c) {
      return c.name == FLAGS_run_case;
    });
    if (found == all.end()) return 1;
    std::cout << RunCase(*found).dump() << std::endl;
    return 0;
  }
  if (FLAGS_numeric != "all" && FLAGS_numeric != "small" &&
      FLAGS_numeric != "none") {
    std::fprintf(stderr, "cdsp_bench: --numeric must be all, small or none\n");
    return 1;
  }
  const std::vector<Case> selected = Selected(all);
  if ((!FLAGS_input_mesh.empty() || !FLAGS_result_mesh.empty()) &&
      (selected.size() != 1 || FLAGS_repetitions != 1)) {
    std::fprintf(stderr,
                 "cdsp_bench: --input_mesh and --result_mesh need one case "
                 "and one repetition\n");
    return 1;
  }
  std::vector<json> rows;
  bool failed = false;
  for (const Case& c : selected) {
    json row = RunRepeated(c.name, "analytic");
    const bool numeric =
        FLAGS_numeric == "all" ||
        (FLAGS_numeric == "small" && row.contains("vertices") &&
         row["vertices"].get<int>() <= FLAGS_numeric_max_vertices);
    if (numeric && !row.contains("error")) {
      const json other = RunRepeated(c.name, "numeric");
      if (other.contains("error")) {
        row["numeric"] = other;
      } else {
        const auto per_evaluation = [](const json& r) {
          return r["jacobian_seconds"].get<double>() /
                 std::max(1, r["jacobian_evaluations"].get<int>());
        };
        row["jacobian_speedup"] = per_evaluation(other) / per_evaluation(row);
        row["solve_speedup"] = other["total_seconds"].get<double>() /
                               row["total_seconds"].get<double>();
        row["numeric"] = other;
      }
    }
    failed = failed || row.contains("error") ||
             (row.contains("numeric") && row["numeric"].contains("error"));
    rows.push_back(row);
    PrintTable({row});
  }
  std::printf("\n");
  PrintTable(rows);
  ReportScaling(rows);
  if (!FLAGS_json.empty())
    WriteFileAtomically(FLAGS_json, json(rows).dump(2) + "\n");
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Benchmarks the reconstruction: time, iterations, memory, σ, analytic "
      "against numeric Jacobians and the "
      "distance to a bare sparse Cholesky factorization.\nUsage: cdsp_bench "
      "[--case=demo|scaling|ladder|suite|NAME,...] "
      "[--json=FILE] [--repetitions=N] [solver flags: "
      "--helpmatch=solver_flags]");
  cdsp::g_arguments.assign(argv, argv + argc);
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  return cdsp::Main();
}
