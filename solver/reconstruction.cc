#include "solver/reconstruction.h"

#include <ceres/ceres.h>
#include <sys/resource.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <thread>

#include "curvature/discrete_geometry.h"
#include "solver/vertex_ordering.h"

namespace cdsp {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Measured constants of the memory estimate (docs/solver.md): the factor's
// supernodal padding and workspace, and the per-vertex objects (residual
// blocks, cost functions, regions, evaluation buffers).
constexpr double kFactorBytesPerNonzero = 10;
constexpr double kBytesPerFreeVertex = 4096;

// Resident memory now, from /proc/self/statm.
double CurrentMemoryMb() {
  long pages = 0, resident = 0;
  if (std::FILE* file = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(file, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(file);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1048576.0);
}

// What the machine can still give: MemAvailable, and a cgroup's limit when
// one is set. 0 when unknown.
double AvailableMemoryMb() {
  double available = 0;
  if (std::FILE* file = std::fopen("/proc/meminfo", "r")) {
    char key[64];
    double kb = 0;
    while (std::fscanf(file, "%63s %lf kB", key, &kb) == 2)
      if (std::string(key) == "MemAvailable:") available = kb / 1024;
    std::fclose(file);
  }
  double max = 0, current = 0;
  std::FILE* limit = std::fopen("/sys/fs/cgroup/memory.max", "r");
  std::FILE* usage = std::fopen("/sys/fs/cgroup/memory.current", "r");
  if (limit != nullptr && usage != nullptr && std::fscanf(limit, "%lf", &max) == 1 &&
      std::fscanf(usage, "%lf", &current) == 1) {
    const double cgroup_free = (max - current) / 1048576;
    if (available == 0 || cgroup_free < available) available = std::max(cgroup_free, 0.0);
  }
  if (limit != nullptr) std::fclose(limit);
  if (usage != nullptr) std::fclose(usage);
  return available;
}

double PeakMemoryMb() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

// Reports each Levenberg–Marquardt iteration.
class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const ReconstructionOptions& options, int outer, Clock::time_point start)
      : options_(options), outer_(outer), start_(start) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    ProgressEvent event;
    event.outer_iteration = outer_;
    event.lm_iteration = summary.iteration;
    event.cost = summary.cost;
    event.step_norm = summary.step_norm;
    event.seconds = Seconds(start_);
    options_.progress(event);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const ReconstructionOptions& options_;
  int outer_;
  Clock::time_point start_;
};

// The free vertices each residual block depends on, as compressed rows.
class ResidualVertices {
 public:
  explicit ResidualVertices(const std::vector<bool>& is_free) : is_free_(is_free) {}
  // Returns how many of them are free.
  int Add(const int* first, const int* last) {
    for (const int* v = first; v != last; ++v)
      if (is_free_[*v]) vertices_.push_back(*v);
    offsets_.push_back(static_cast<int>(vertices_.size()));
    return offsets_.back() - offsets_.end()[-2];
  }
  const std::vector<int>& offsets() const { return offsets_; }
  const std::vector<int>& vertices() const { return vertices_; }

 private:
  const std::vector<bool>& is_free_;
  std::vector<int> offsets_{0}, vertices_;
};

// Ends a solve, at its last accepted iterate, when asked to stop.
class InterruptCheck : public ceres::IterationCallback {
 public:
  explicit InterruptCheck(const std::function<bool()>& interrupted) : interrupted_(interrupted) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return interrupted_() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<bool()>& interrupted_;
};

// Ends a solve after a number of accepted steps.
class StepLimit : public ceres::IterationCallback {
 public:
  explicit StepLimit(int steps) : steps_(steps) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0 && summary.step_is_successful && ++taken_ >= steps_)
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  int steps_, taken_ = 0;
};

// Memory the solver will need, from the matrices it is about to allocate
// (scalar non-zeros: 3 × 3 per block of vertices): the Jacobian and JᵀJ in
// compressed rows (8-byte value, 4-byte column), the supernodal factor
// (values, padded), and what Ceres keeps per parameter and residual.
// Refuses when it exceeds `limit_mb` (0: the memory available now, plus
// what the process already holds).
void CheckMemory(const CouplingGraph& graph, long jacobian_nonzeros, double factor_nonzeros, double limit_mb,
                 ReconstructionReport& report) {
  const double free = graph.num_vertices();
  const double normal_nonzeros = 9 * graph.neighbours.size() / 2.0 + 6 * free;
  const double scalar_factor = 9 * (factor_nonzeros - free) + 6 * free;
  const double bytes = 12.0 * jacobian_nonzeros + 12 * normal_nonzeros + kFactorBytesPerNonzero * scalar_factor +
                       kBytesPerFreeVertex * free;
  const double held_mb = CurrentMemoryMb();
  const double needed_mb = bytes / (1 << 20);
  report.estimated_memory_mb = held_mb + needed_mb;
  report.factor_nonzeros = scalar_factor;
  const double limit = limit_mb > 0 ? limit_mb : AvailableMemoryMb() + held_mb;
  if (limit > 0 && report.estimated_memory_mb > limit) {
    char message[400];
    std::snprintf(message, sizeof message,
                  "reconstruction: the solve needs about %.0f MB more (%.0f free vertices: %.3g M Jacobian and "
                  "%.3g M factor non-zeros) on top of the %.0f MB in use, but %s %.0f MB; use a coarser mesh, fix "
                  "more vertices, or raise the limit",
                  needed_mb, free, jacobian_nonzeros / 1e6, scalar_factor / 1e6, held_mb,
                  limit_mb > 0 ? "the limit is" : "the machine has", limit);
    throw InsufficientMemoryError(message);
  }
}

// Faces whose normal turned by more than 90° from `before`, and faces of
// (numerically) zero area in `after`.
void CountBadFaces(const Mesh& before, const Mesh& after, int* flipped, int* degenerate) {
  *flipped = *degenerate = 0;
  for (const auto& f : after.faces) {
    const Eigen::Vector3d n0 =
        (before.vertex(f[1]) - before.vertex(f[0])).cross(before.vertex(f[2]) - before.vertex(f[0]));
    const Eigen::Vector3d a = after.vertex(f[0]), b = after.vertex(f[1]), c = after.vertex(f[2]);
    const Eigen::Vector3d n1 = (b - a).cross(c - a);
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!(n1.norm() > 1e-12 * longest)) ++*degenerate;
    else if (n0.dot(n1) < 0) ++*flipped;
  }
}

}  // namespace

ReconstructionResult Reconstruct(const Mesh& mesh, const MultiScaleTargets& targets,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options) {
  const Clock::time_point start = Clock::now();
  const int n = mesh.num_vertices();
  if (static_cast<int>(fixed.size()) != n) {
    throw InvalidInputError("reconstruction: " + std::to_string(fixed.size()) +
                            " fixed flags for " + std::to_string(n) + " vertices");
  }
  if (options.max_outer_iterations < 1 || options.max_lm_iterations < 1 || options.max_lm_steps < 0)
    throw InvalidInputError("reconstruction: iteration limits must be at least 1 (the step limit at least 0)");
  if (!(options.initial_trust_radius > 0 && std::isfinite(options.initial_trust_radius)))
    throw InvalidInputError("reconstruction: the initial trust radius must be a positive finite number");
  const ShapeEnergy energy(mesh, targets, options);
  const std::vector<bool>& referenced = energy.referenced();
  std::vector<bool> is_free(n);
  for (int v = 0; v < n; ++v) is_free[v] = referenced[v] && !fixed[v];
  if (std::find(is_free.begin(), is_free.end(), true) == is_free.end())
    throw InvalidInputError("reconstruction: every vertex is fixed; there is nothing to solve");

  ReconstructionReport report;
  Mesh current = mesh;
  double best_sigma = 0;
  std::vector<double> best_per_scale(targets.size(), 0);
  std::vector<int> elimination_positions;
  for (int outer = 0; outer < options.max_outer_iterations; ++outer) {
    if (options.interrupted && options.interrupted()) {
      report.interrupted = true;
      break;
    }
    // The reference of this outer iteration is the current shape.
    const Mesh& reference = current;
    std::vector<double> x = reference.positions;
    ceres::Problem::Options problem_options;
    ceres::Problem problem(problem_options);
    const EnergyBlocks terms = energy.AddTo(problem, x.data(), reference);
    for (int v = 0; v < n; ++v)
      if (referenced[v] && fixed[v]) problem.SetParameterBlockConstant(&x[3 * v]);
    // The free vertices each block couples, and the Jacobian's non-zeros.
    ResidualVertices coupling(is_free);
    long jacobian_nonzeros = 0;
    int block = 0;
    for (const auto* term : {&terms.curvature, &terms.metric, &terms.guard, &terms.displacement}) {
      for (ceres::ResidualBlockId id : *term) {
        const int* first = terms.vertices.data() + terms.vertex_offsets[block];
        const int* last = terms.vertices.data() + terms.vertex_offsets[block + 1];
        jacobian_nonzeros += 3L * problem.GetCostFunctionForResidualBlock(id)->num_residuals() *
                             coupling.Add(first, last);
        ++block;
      }
    }
    SolveInspection inspection;
    inspection.outer_iteration = outer;
    inspection.problem = &problem;
    for (int v = 0; v < n; ++v)
      if (is_free[v]) inspection.free_blocks.push_back(&x[3 * v]);
    if (outer == 0) {
      report.unknowns = 3 * static_cast<int>(inspection.free_blocks.size());
      report.jacobian_nonzeros = jacobian_nonzeros;
    }
    if (outer == 0) {
      report.curvature_energy_before = BlocksCost(problem, terms.curvature);
      report.metric_energy_before = BlocksCost(problem, terms.metric);
      report.displacement_energy_before = BlocksCost(problem, terms.displacement);
    }

    if (outer == 0 && !inspection.free_blocks.empty()) {
      // The free vertices' coupling graph gives both the elimination order
      // and, before the solver allocates its matrices, their size. The
      // residuals' structure is the same in every outer iteration.
      std::vector<int> free_index(n, -1);
      for (int v = 0, k = 0; v < n; ++v)
        if (is_free[v]) free_index[v] = k++;
      std::vector<int> vertices(coupling.vertices().size());
      for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = free_index[coupling.vertices()[i]];
      const CouplingGraph graph =
          BuildCouplingGraph(static_cast<int>(inspection.free_blocks.size()), coupling.offsets(), vertices);
      double factor_nonzeros = 0;
      elimination_positions = NestedDissectionPositions(graph, &factor_nonzeros);
      CheckMemory(graph, jacobian_nonzeros, factor_nonzeros, options.memory_limit_mb, report);
    }
    ceres::Solver::Options solver;
    if (options.ordering == FillOrdering::kNestedDissection && !inspection.free_blocks.empty()) {
      // One group per free vertex, numbered in elimination order: Ceres then
      // eliminates in exactly this order (constrained minimum degree with
      // singleton groups). Fixed blocks are constant and drop out.
      // The residuals' structure is the same in every outer iteration.
      inspection.elimination_positions = elimination_positions;
      auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
      for (std::size_t k = 0; k < inspection.free_blocks.size(); ++k)
        ordering->AddElementToGroup(inspection.free_blocks[k], inspection.elimination_positions[k]);
      const int last = static_cast<int>(inspection.free_blocks.size());
      for (int v = 0; v < n; ++v)
        if (referenced[v] && fixed[v]) ordering->AddElementToGroup(&x[3 * v], last);
      solver.linear_solver_ordering = ordering;
    }
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solver.max_num_iterations = options.max_lm_iterations;
    solver.initial_trust_region_radius = options.initial_trust_radius;
    solver.num_threads = options.threads > 0 ? options.threads
                                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    double initial_cost = 0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &initial_cost, nullptr, nullptr, nullptr);
    if (!std::isfinite(initial_cost))
      throw SolverError("the energy is not finite at the start of outer iteration " + std::to_string(outer + 1) +
                        " (targets far beyond the mesh's curvatures?)");
    solver.function_tolerance = options.epsilon;
    solver.gradient_tolerance = options.epsilon * options.epsilon * (1 + initial_cost);
    solver.parameter_tolerance = options.epsilon;
    solver.logging_type = ceres::SILENT;
    ProgressCallback progress(options, outer, start);
    if (options.progress) solver.callbacks.push_back(&progress);
    InterruptCheck interrupt_check(options.interrupted);
    if (options.interrupted) solver.callbacks.push_back(&interrupt_check);
    StepLimit step_limit(options.max_lm_steps);
    if (options.max_lm_steps > 0) solver.callbacks.push_back(&step_limit);
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (!summary.IsSolutionUsable()) {
      throw SolverError("the solver failed in outer iteration " + std::to_string(outer + 1) + ": " +
                        summary.message);
    }
    const int lm_iterations = static_cast<int>(summary.iterations.size()) - 1;
    report.lm_iterations += lm_iterations;
    report.lm_iterations_per_outer_iteration.push_back(lm_iterations);
    report.rejected_lm_steps += summary.num_unsuccessful_steps;
    report.jacobian_evaluations += summary.num_jacobian_evaluations;
    report.residual_evaluations += summary.num_residual_evaluations;
    if (options.inspect_solve) {
      inspection.trust_region_radius = summary.iterations.back().trust_region_radius;
      options.inspect_solve(inspection);
    }
    for (double value : x) {
      if (!std::isfinite(value)) throw SolverError("the solver produced non-finite positions");
    }
    report.jacobian_seconds += summary.jacobian_evaluation_time_in_seconds;
    report.residual_seconds += summary.residual_evaluation_time_in_seconds;
    report.linear_solver_seconds += summary.linear_solver_time_in_seconds;
    report.minimizer_seconds += summary.minimizer_time_in_seconds;

    Score score;
    try {
      score = energy.Evaluate(x.data());
    } catch (const DegenerateGeometryError& e) {
      throw SolverError(std::string("the solve made the mesh degenerate: ") + e.what());
    }
    Mesh candidate = current;
    candidate.positions = x;
    const double sigma = score.overall.sigma();
    if (!std::isfinite(sigma))
      throw SolverError("σ is not finite after outer iteration " + std::to_string(outer + 1) +
                        " (targets far beyond the mesh's curvatures?)");
    if (outer > 0 && sigma < best_sigma) {  // never lower σ: keep the previous shape
      report.interrupted = options.interrupted && options.interrupted();
      break;
    }
    const double gain = sigma - best_sigma;
    current = std::move(candidate);
    best_sigma = sigma;
    for (std::size_t s = 0; s < targets.size(); ++s) {
      best_per_scale[s] = score.per_scale[s].defined() ? score.per_scale[s].sigma()
                                                       : std::numeric_limits<double>::quiet_NaN();
    }
    report.sigma_per_outer_iteration.push_back(sigma);
    report.outer_iterations = outer + 1;
    report.curvature_energy_after = BlocksCost(problem, terms.curvature);
    report.metric_energy_after = BlocksCost(problem, terms.metric);
    report.displacement_energy_after = BlocksCost(problem, terms.displacement);
    if (options.progress) {
      ProgressEvent event;
      event.outer = true;
      event.outer_iteration = outer;
      event.cost = summary.final_cost;
      event.sigma = sigma;
      event.seconds = Seconds(start);
      options.progress(event);
    }
    if (options.interrupted && options.interrupted()) {
      report.interrupted = true;
      break;
    }
    if (outer > 0 && gain < options.min_sigma_gain) break;
  }

  CountBadFaces(mesh, current, &report.flipped_faces, &report.degenerate_faces);
  if (report.flipped_faces > 0 || report.degenerate_faces > 0) {
    throw SolverError("the result has " + std::to_string(report.flipped_faces) + " flipped and " +
                      std::to_string(report.degenerate_faces) + " degenerate faces");
  }
  report.sigma = best_sigma;
  report.sigma_per_scale = best_per_scale;
  double angle_sum = 0;
  int angles = 0;
  constexpr double kDegrees = 180 / 3.14159265358979323846;
  report.smallest_angle_degrees = mesh.faces.empty() ? 0 : 180;
  for (const auto& f : mesh.faces) {
    for (int j = 0; j < 3; ++j) {
      const int a = f[j], b = f[(j + 1) % 3], c = f[(j + 2) % 3];
      const double after = CornerAngle(current.vertex(a), current.vertex(b), current.vertex(c));
      const double change = std::abs(after - CornerAngle(mesh.vertex(a), mesh.vertex(b), mesh.vertex(c))) * kDegrees;
      report.smallest_angle_degrees = std::min(report.smallest_angle_degrees, after * kDegrees);
      angle_sum += change * change;
      report.angle_change_max_degrees = std::max(report.angle_change_max_degrees, change);
      ++angles;
    }
  }
  report.angle_change_rms_degrees = angles > 0 ? std::sqrt(angle_sum / angles) : 0;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  double largest = 0;
  for (int v = 0; v < n; ++v) {
    if (!referenced[v]) continue;
    low = low.cwiseMin(mesh.vertex(v));
    high = high.cwiseMax(mesh.vertex(v));
    largest = std::max(largest, (current.vertex(v) - mesh.vertex(v)).norm());
    report.fixed_vertices += fixed[v];
    report.free_vertices += is_free[v];
  }
  report.max_displacement_relative = largest / (high - low).norm();
  report.total_seconds = Seconds(start);
  report.peak_memory_mb = PeakMemoryMb();
  return {std::move(current), report};
}

}  // namespace cdsp
