#include "cdsp/solver/reconstruction.h"

#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <thread>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/solver/multilevel.h"
#include "cdsp/solver/option_table.h"
#include "cdsp/solver/process_memory.h"
#include "cdsp/solver/reference_resets.h"
#include "cdsp/solver/vertex_ordering.h"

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

// The vertices, free or not, in the order of the free vertices' indices:
// index[v] is vertex v's place among the free ones, −1 for the others.
struct FreeVertices {
  std::vector<bool> is_free;
  std::vector<int> index;
  int count = 0;
};

FreeVertices FindFreeVertices(const std::vector<bool>& referenced,
                              const std::vector<bool>& fixed) {
  FreeVertices free;
  const int n = static_cast<int>(referenced.size());
  free.is_free.resize(n);
  free.index.assign(n, -1);
  for (int v = 0; v < n; ++v) {
    free.is_free[v] = referenced[v] && !fixed[v];
    if (free.is_free[v]) free.index[v] = free.count++;
  }
  return free;
}

void CheckArguments(const Mesh& mesh, const std::vector<bool>& fixed,
                    const ReconstructionOptions& options) {
  if (static_cast<int>(fixed.size()) != mesh.num_vertices()) {
    throw InvalidInputError("reconstruction: " + std::to_string(fixed.size()) +
                            " fixed flags for " +
                            std::to_string(mesh.num_vertices()) + " vertices");
  }
  CheckOptions(options);
  if (options.single_solve && options.max_lm_steps < 1)
    throw InvalidInputError(
        "reconstruction: with single_solve the step limit must be at least 1 "
        "(0, each outer iteration solved to convergence, needs single_solve "
        "off)");
  if (!(options.max_trust_radius >= options.initial_trust_radius &&
        std::isfinite(options.max_trust_radius)))
    throw InvalidInputError(
        "reconstruction: the largest trust radius must be finite and at "
        "least the initial one");
}

// One outer iteration's problem (or, with single_solve, a whole
// evolution's) over its own copy of the positions.
struct OuterProblem {
  std::vector<double> x;
  std::unique_ptr<MeshFoldGuard> guard;
  std::unique_ptr<ReferenceResets> resets;  // with single_solve
  std::unique_ptr<ceres::Problem> problem;  // destroyed before the above
  EnergyBlocks terms;
};

// The fold guard as one evaluation callback and one verdict row, not a
// residual per face: a sixth of the Jacobian's non-zeros fewer. The verdict
// comes first, so a folded trial point costs no other evaluation. With
// single_solve, the reference resets are the problem's callback, and the
// constant cost sits on the same free vertex.
OuterProblem BuildProblem(const ShapeEnergy& energy, const Mesh& reference,
                          const std::vector<bool>& fixed, double metric_scale,
                          const ReconstructionOptions& options) {
  OuterProblem outer;
  outer.x = reference.positions;
  const int n = reference.num_vertices();
  int anchor = 0;  // the first free vertex
  while (anchor < n && !(energy.referenced()[anchor] && !fixed[anchor]))
    ++anchor;
  auto refusals = std::make_shared<std::atomic<int>>(0);
  ceres::Problem::Options problem_options;
  if (energy.options().fold_guard && anchor < n) {
    outer.guard = energy.MakeFoldGuard(outer.x.data(), refusals);
    problem_options.evaluation_callback = outer.guard.get();
  }
  if (options.single_solve && anchor < n) {
    outer.resets = std::make_unique<ReferenceResets>(
        energy, outer.x.data(), options.max_lm_steps, outer.guard.get());
    problem_options.evaluation_callback = outer.resets.get();
  }
  outer.problem = std::make_unique<ceres::Problem>(problem_options);
  if (outer.guard)
    outer.problem->AddResidualBlock(new FoldVerdict(outer.guard.get()), nullptr,
                                    &outer.x[3 * anchor]);
  outer.terms = energy.AddTo(*outer.problem, outer.x.data(), reference,
                             /*per_face_guards=*/false, metric_scale);
  outer.terms.guard_refusals = refusals;
  if (outer.resets) {
    auto* offset = new ConstantCost;
    outer.problem->AddResidualBlock(offset, nullptr, &outer.x[3 * anchor]);
    outer.resets->Attach(outer.terms, offset);
  }
  for (int v = 0; v < n; ++v)
    if (energy.referenced()[v] && fixed[v])
      outer.problem->SetParameterBlockConstant(&outer.x[3 * v]);
  return outer;
}

// The free vertices each residual block depends on, as read from the
// problem (compressed rows of free indices), and the Jacobian's non-zeros.
struct Coupling {
  std::vector<int> offsets{0}, vertices;
  long jacobian_nonzeros = 0;
};

Coupling CouplingOf(const OuterProblem& outer, const FreeVertices& free) {
  Coupling coupling;
  std::vector<ceres::ResidualBlockId> residuals;
  outer.problem->GetResidualBlocks(&residuals);
  std::vector<double*> blocks;
  for (ceres::ResidualBlockId id : residuals) {
    outer.problem->GetParameterBlocksForResidualBlock(id, &blocks);
    int free_blocks = 0;
    for (const double* block : blocks) {
      const int index = free.index[(block - outer.x.data()) / 3];
      if (index < 0) continue;
      coupling.vertices.push_back(index);
      ++free_blocks;
    }
    coupling.offsets.push_back(static_cast<int>(coupling.vertices.size()));
    coupling.jacobian_nonzeros +=
        3L *
        outer.problem->GetCostFunctionForResidualBlock(id)->num_residuals() *
        free_blocks;
  }
  return coupling;
}

// Memory the solver will need, from the matrices it is about to allocate
// (scalar non-zeros: 3 × 3 per block of vertices): the Jacobian and JᵀJ in
// compressed rows (8-byte value, 4-byte column), the supernodal factor
// (values, padded), and what Ceres keeps per parameter and residual.
// Refuses when it exceeds `limit_mb` (0: the memory available now, plus
// what the process already holds).
// With conjugate gradients there is neither JᵀJ nor a factor, only the
// preconditioner's 3 × 3 diagonal blocks (`factor_nonzeros` 0).
void CheckMemory(const CouplingGraph& graph, long jacobian_nonzeros,
                 double factor_nonzeros, double limit_mb,
                 ReconstructionReport& report) {
  const double free = graph.num_vertices();
  const bool factor = factor_nonzeros > 0;
  const double normal_nonzeros =
      factor ? 9 * graph.neighbours.size() / 2.0 + 6 * free : 0;
  const double scalar_factor =
      factor ? 9 * (factor_nonzeros - free) + 6 * free : 9 * free;
  const double bytes = 12.0 * jacobian_nonzeros + 12 * normal_nonzeros +
                       kFactorBytesPerNonzero * scalar_factor +
                       kBytesPerFreeVertex * free;
  const double held_mb = CurrentMemoryMb();
  const double needed_mb = bytes / (1 << 20);
  report.estimated_memory_mb = held_mb + needed_mb;
  report.factor_nonzeros = scalar_factor;
  const double limit = limit_mb > 0 ? limit_mb : AvailableMemoryMb() + held_mb;
  if (limit > 0 && report.estimated_memory_mb > limit) {
    char matrices[120];
    if (factor)
      std::snprintf(matrices, sizeof matrices,
                    "%.3g M Jacobian and %.3g M factor non-zeros",
                    jacobian_nonzeros / 1e6, scalar_factor / 1e6);
    else
      std::snprintf(matrices, sizeof matrices,
                    "%.3g M Jacobian non-zeros, conjugate gradients",
                    jacobian_nonzeros / 1e6);
    char message[400];
    std::snprintf(message, sizeof message,
                  "reconstruction: the solve needs about %.0f MB more (%.0f "
                  "free vertices: %s) on top of the %.0f MB in use, but "
                  "%s %.0f MB; use a coarser mesh, fix "
                  "more vertices, or raise the limit",
                  needed_mb, free, matrices, held_mb,
                  limit_mb > 0 ? "the limit is" : "the machine has", limit);
    throw InsufficientMemoryError(message);
  }
}

// The elimination position of each free vertex (nested dissection of the
// coupling graph), after the memory check its factor's size allows; none
// with conjugate gradients, which LinearSolver::kAuto chooses (in
// report.linear_solver) where the factor does not fit. The
// residuals' structure is the same in every outer iteration but for the
// hinge barriers, whose vertices the curvature terms mostly couple already.
std::vector<int> PlanFactorization(const OuterProblem& outer,
                                   const FreeVertices& free,
                                   const ReconstructionOptions& options,
                                   ReconstructionReport& report) {
  const Coupling coupling = CouplingOf(outer, free);
  report.unknowns = 3 * free.count;
  report.jacobian_nonzeros = coupling.jacobian_nonzeros;
  const CouplingGraph graph =
      BuildCouplingGraph(free.count, coupling.offsets, coupling.vertices);
  if (options.linear_solver != LinearSolver::kConjugateGradients) {
    double factor_nonzeros = 0;
    std::vector<int> positions =
        NestedDissectionPositions(graph, &factor_nonzeros);
    report.linear_solver = LinearSolver::kSparseCholesky;
    if (options.linear_solver == LinearSolver::kSparseCholesky) {
      CheckMemory(graph, coupling.jacobian_nonzeros, factor_nonzeros,
                  options.memory_limit_mb, report);
      return positions;
    }
    try {
      CheckMemory(graph, coupling.jacobian_nonzeros, factor_nonzeros,
                  AutoCholeskyLimitMb(options.memory_limit_mb,
                                      AvailableMemoryMb(), CurrentMemoryMb()),
                  report);
      return positions;
    } catch (const InsufficientMemoryError&) {
      // kAuto: the factor does not fit; conjugate gradients need J alone.
    }
  }
  report.linear_solver = LinearSolver::kConjugateGradients;
  CheckMemory(graph, coupling.jacobian_nonzeros, 0, options.memory_limit_mb,
              report);
  return {};
}

// One ordering group per free vertex, numbered in elimination order: Ceres
// then eliminates in exactly this order (constrained minimum degree with
// singleton groups). Fixed blocks are constant and drop out.
std::shared_ptr<ceres::ParameterBlockOrdering> EliminationOrdering(
    OuterProblem& outer, const FreeVertices& free,
    const std::vector<int>& positions) {
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (int v = 0; v < static_cast<int>(free.index.size()); ++v) {
    if (free.index[v] >= 0)
      ordering->AddElementToGroup(&outer.x[3 * v], positions[free.index[v]]);
    else if (outer.problem->HasParameterBlock(&outer.x[3 * v]))
      ordering->AddElementToGroup(&outer.x[3 * v], free.count);
  }
  return ordering;
}

// Ceres' options for one solve: the strategy, the linear solver, and the
// convergence test of Eq. 14 (see ReconstructionOptions::max_lm_iterations).
ceres::Solver::Options SolverOptions(const ReconstructionOptions& options,
                                     LinearSolver linear_solver,
                                     double radius) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  if (linear_solver == LinearSolver::kConjugateGradients) {
    // Inexact steps: CG on the normal equations, ended at Ceres' forcing
    // sequence (eta), preconditioned by JᵀJ's 3 × 3 diagonal blocks.
    solver.linear_solver_type = ceres::CGNR;
    solver.preconditioner_type = ceres::JACOBI;
    solver.max_linear_solver_iterations = options.max_cg_iterations;
  }
  solver.trust_region_strategy_type = options.strategy == StepStrategy::kDogleg
                                          ? ceres::DOGLEG
                                          : ceres::LEVENBERG_MARQUARDT;
  solver.max_num_iterations = options.max_lm_iterations;
  solver.initial_trust_region_radius = radius;
  solver.max_trust_region_radius = options.max_trust_radius;
  solver.num_threads =
      options.threads > 0
          ? options.threads
          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  solver.function_tolerance = options.epsilon;
  solver.gradient_tolerance =
      0;  // SolveMonitor tests it, relative to the initial cost
  solver.parameter_tolerance = options.epsilon;
  solver.logging_type = ceres::SILENT;
  if (options.single_solve) {
    // One solve holds every outer iteration; the constant cost grows with
    // the resets, so Ceres' relative cost test would end it early: the
    // outer iterations' σ test ends it instead.
    solver.max_num_iterations =
        options.max_lm_iterations * options.max_outer_iterations;
    solver.function_tolerance = 0;
  }
  return solver;
}

// Watches one solve: reports progress, tells why each rejected step was
// rejected, and ends the solve when interrupted or after the step limit.
class SolveMonitor : public ceres::IterationCallback {
 public:
  // `outer` is read at each iteration: a single solve moves it on.
  SolveMonitor(const ReconstructionOptions& options, const int& outer,
               Clock::time_point start, const std::atomic<int>& guard_refusals,
               ReconstructionReport& report,
               const ReferenceResets* resets = nullptr)
      : options_(options),
        outer_(outer),
        start_(start),
        guard_refusals_(guard_refusals),
        report_(report),
        resets_(resets),
        refusals_seen_(guard_refusals.load()) {}

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    const int refusals = guard_refusals_.load();
    bool refused = false;  // by the fold guard or a wall
    if (summary.iteration > 0 && !summary.step_is_successful) {
      if (refusals > refusals_seen_) {
        ++report_.rejected_by_guard;
        refused = true;
      } else if (!summary.step_is_valid || !(std::abs(summary.cost) < 1e300)) {
        ++report_.rejected_non_finite;
        refused = true;
      } else {
        ++report_.rejected_cost_increase;
      }
    }
    refusals_seen_ = refusals;
    last_iteration_ = summary.iteration;
    last_cost_ = summary.cost - (resets_ != nullptr ? resets_->offset() : 0);
    if (summary.iteration == 0 || summary.step_is_successful)
      last_accepted_cost_ = last_cost_;
    if (options_.progress) {
      // A reset inside this iteration ended the outer iteration it names;
      // its cost is the last reference's energy at the point.
      const double cost = has_deferred_
                              ? summary.cost - resets_->offset_before_reset()
                              : last_cost_;
      ProgressEvent event;
      event.outer_iteration =
          has_deferred_ ? deferred_.outer_iteration : outer_;
      event.lm_iteration = summary.iteration;
      event.cost = cost;
      event.step_norm = summary.step_norm;
      event.seconds = Seconds(start_);
      options_.progress(event);
      if (has_deferred_) {
        deferred_.cost = cost;
        options_.progress(deferred_);
      }
    }
    has_deferred_ = false;
    // The radius is kept before a reset can end the solve: the next
    // problem starts from it (a solve that ended at its one accepted step
    // otherwise restarted at the initial radius and refused its way down
    // again).
    if (summary.iteration > 0 && summary.step_is_successful)
      last_accepted_radius_ = summary.trust_region_radius;
    // Eq. 14's gradient test, relative to the solve's initial cost, which
    // only iteration 0 knows (evaluating it beforehand cost a full pass).
    if (summary.iteration == 0)
      gradient_tolerance_ =
          options_.epsilon * options_.epsilon * (1 + last_cost_);
    if (summary.iteration == 0 || summary.step_is_successful) {
      if (summary.gradient_max_norm <= gradient_tolerance_) {
        converged_ = true;
        return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
      }
    }
    if (resets_ != nullptr && resets_->finished())
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    if (refused && stop_at_refusal_ && summary.iteration == 1) {
      stopped_at_refusal_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (summary.iteration > 0 && summary.step_is_successful) {
      if (resets_ == nullptr && options_.max_lm_steps > 0 &&
          ++accepted_ >= options_.max_lm_steps)
        return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (options_.interrupted && options_.interrupted())
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

  /// Ends the solve when its first step is refused by the fold guard or a
  /// wall, and says so (stopped_at_refusal): a new problem with a stiffer
  /// metric term costs less than the refused steps in a row that would
  /// shrink a fresh problem's trust radius instead (five of them from the
  /// initial radius on a 133k-vertex mesh, each a factorization).
  void StopAtRefusal() { stop_at_refusal_ = true; }
  bool stopped_at_refusal() const { return stopped_at_refusal_; }
  /// Whether Eq. 14's gradient test ended the solve.
  bool converged() const { return converged_; }
  /// The radius after the last accepted step; 0 when none was accepted.
  double last_accepted_radius() const { return last_accepted_radius_; }
  /// The last iteration seen (0: the solve's start), and the cost of the
  /// last accepted one.
  int last_iteration() const { return last_iteration_; }
  double last_accepted_cost() const { return last_accepted_cost_; }
  /// An outer iteration's event, to report after the iteration in which
  /// the reset ended it.
  void Defer(const ProgressEvent& event) {
    deferred_ = event;
    has_deferred_ = true;
  }

 private:
  const ReconstructionOptions& options_;
  const int& outer_;
  Clock::time_point start_;
  const std::atomic<int>& guard_refusals_;
  ReconstructionReport& report_;
  const ReferenceResets* resets_;
  int refusals_seen_;
  int last_iteration_ = 0;
  double last_cost_ = 0, last_accepted_cost_ = 0;
  ProgressEvent deferred_;
  bool has_deferred_ = false;
  int accepted_ = 0;
  double last_accepted_radius_ = 0;
  double gradient_tolerance_ = 0;
  bool converged_ = false;
  bool stop_at_refusal_ = false;
  bool stopped_at_refusal_ = false;
};

void AddSolveStatistics(const ceres::Solver::Summary& summary,
                        const ReconstructionOptions& options,
                        ReconstructionReport& report) {
  const int lm_iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.lm_iterations += lm_iterations;
  if (!options.single_solve)  // the resets record their own
    report.lm_iterations_per_outer_iteration.push_back(lm_iterations);
  report.rejected_lm_steps += summary.num_unsuccessful_steps;
  report.factorizations +=
      report.linear_solver == LinearSolver::kConjugateGradients ? 0
      : options.strategy == StepStrategy::kDogleg
          ? summary.num_successful_steps + (lm_iterations > 0 ? 1 : 0)
          : lm_iterations;
  report.jacobian_evaluations += summary.num_jacobian_evaluations;
  report.residual_evaluations += summary.num_residual_evaluations;
  report.jacobian_seconds += summary.jacobian_evaluation_time_in_seconds;
  report.residual_seconds += summary.residual_evaluation_time_in_seconds;
  report.linear_solver_seconds += summary.linear_solver_time_in_seconds;
  report.minimizer_seconds += summary.minimizer_time_in_seconds;
}

// Faces folded over more than half of their edge neighbours (their
// normals further apart than the fold guard allows), and faces of
// (numerically) zero area.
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

// Angles, slivers, displacement and shape sanity of the result against the
// input.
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

// The metric evolution's state between solves.
struct Evolution {
  Mesh current;  // where the evolution is: the next reference
  // The best shape so far (empty: the start, `energy`'s mesh), its σ and
  // σ per scale: the result. An outer iteration that lowers σ moves `current`
  // on but not these.
  std::vector<double> best;
  double sigma = 0;
  std::vector<double> sigma_per_scale;
  std::vector<int> elimination_positions;
  double radius = 0;
  double metric_scale = 1;  // the continuation's (metric_continuation_floor)
  double stiffening = 1;    // on refusals (max_metric_stiffening)
  int refusals_seen = 0;    // the report's refusals at the last outer end
  bool planned = false;     // the first problem's bookkeeping is done
  int slow_outer_iterations = 0;  // in a row, gaining under min_sigma_gain
  // A level of a solve on several levels ends at its first outer iteration
  // gaining less than this (0: the one-level rule), once its σ is within
  // kLevelShortfall of `promised`, the σ the coarser level reached.
  double level_gain = 0;
  double promised = -std::numeric_limits<double>::infinity();
  double last_gain = 0;  // the last outer iteration's
  StopReason stop = StopReason::kOuterIterationLimit;
};

// Below the coarser level's σ by more than this, a level is far from what
// it was promised: the one-level stopping rule applies to it, and a result
// that ends there says so (ReconstructionReport::shortfall).
constexpr double kLevelShortfall = 0.05;

// The metric weight's factor for the next solve or reference.
double MetricScale(const Evolution& evolution) {
  return evolution.metric_scale * evolution.stiffening;
}

// After an outer iteration: a stiffer metric term if a step was refused
// by the fold guard or a wall since the last one, else a lighter one.
void Stiffen(const ReconstructionOptions& options,
             const ReconstructionReport& report, Evolution& evolution) {
  const int refusals = report.rejected_by_guard + report.rejected_non_finite;
  evolution.stiffening =
      refusals > evolution.refusals_seen
          ? std::min(3 * evolution.stiffening, options.max_metric_stiffening)
          : std::max(1.0, evolution.stiffening / std::sqrt(2.0));
  evolution.refusals_seen = refusals;
}

// `score` (at `x`) becomes the best shape.
void KeepBest(const Score& score, const std::vector<double>& x,
              Evolution& evolution) {
  evolution.best = x;
  evolution.sigma = score.overall.sigma();
  evolution.sigma_per_scale.clear();
  for (const auto& scale : score.per_scale)
    evolution.sigma_per_scale.push_back(
        scale.defined() ? scale.sigma()
                        : std::numeric_limits<double>::quiet_NaN());
}

// One outer iteration: a solve from `evolution.current` as the reference.
// Returns false when the metric evolution should stop.
// Hands the solved problem to options.inspect_solve (cdsp_bench's floor).
void Inspect(int outer, OuterProblem& problem, const FreeVertices& free,
             const ReconstructionOptions& options, const Evolution& evolution,
             const ceres::Solver::Summary& summary) {
  SolveInspection inspection;
  inspection.outer_iteration = outer;
  inspection.problem = problem.problem.get();
  for (std::size_t v = 0; v < free.is_free.size(); ++v)
    if (free.is_free[v]) inspection.free_blocks.push_back(&problem.x[3 * v]);
  if (options.ordering == FillOrdering::kNestedDissection)
    inspection.elimination_positions = evolution.elimination_positions;
  inspection.trust_region_radius =
      summary.iterations.back().trust_region_radius;
  options.inspect_solve(inspection);
}

SolverError NotFiniteAtStart(int outer) {
  return SolverError(
      "the energy is not finite at the start of outer iteration " +
      std::to_string(outer + 1) +
      " (targets far beyond the mesh's curvatures?)");
}

// Ceres' solve of one outer iteration, with the errors that end the
// reconstruction.
ceres::Solver::Summary Solve(int outer, OuterProblem& problem,
                             const FreeVertices& free,
                             const ReconstructionOptions& options,
                             SolveMonitor& monitor, Evolution& evolution,
                             ReconstructionReport& report) {
  ceres::Solver::Options solver =
      SolverOptions(options, report.linear_solver, evolution.radius);
  if (options.ordering == FillOrdering::kNestedDissection &&
      report.linear_solver == LinearSolver::kSparseCholesky)
    solver.linear_solver_ordering =
        EliminationOrdering(problem, free, evolution.elimination_positions);
  solver.callbacks.push_back(&monitor);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, problem.problem.get(), &summary);
  // The start is the last shape, valid by construction: only an energy
  // that overflows fails there.
  if (summary.iterations.empty() || !std::isfinite(summary.initial_cost))
    throw NotFiniteAtStart(outer);
  if (!summary.IsSolutionUsable())
    throw SolverError("the solver failed in outer iteration " +
                      std::to_string(outer + 1) + ": " + summary.message);
  AddSolveStatistics(summary, options, report);
  if (options.carry_trust_radius && monitor.last_accepted_radius() > 0)
    evolution.radius =
        std::min(monitor.last_accepted_radius(), options.initial_trust_radius);
  if (options.inspect_solve)
    Inspect(outer, problem, free, options, evolution, summary);
  for (double value : problem.x)
    if (!std::isfinite(value))
      throw SolverError("the solver produced non-finite positions");
  return summary;
}

// σ of the solved shape (Eq. 16); the solve may have broken the mesh.
Score ScoreOf(int outer, const ShapeEnergy& energy,
              const OuterProblem& problem) {
  Score score;
  try {
    score = energy.Evaluate(problem.x.data());
  } catch (const DegenerateGeometryError& e) {
    throw SolverError(std::string("the solve made the mesh degenerate: ") +
                      e.what());
  }
  if (!std::isfinite(score.overall.sigma()))
    throw SolverError("σ is not finite after outer iteration " +
                      std::to_string(outer + 1) +
                      " (targets far beyond the mesh's curvatures?)");
  return score;
}

// Whether the metric evolution goes on after an outer iteration gained
// `gain`: not after two in a row below min_sigma_gain (a single short step
// after rejected ones can gain little where the next gains again), unless
// the continuation can still lighten the metric term, which it does below
// ten times that.
bool KeepEvolving(int outer, double gain, const ReconstructionOptions& options,
                  Evolution& evolution) {
  if (evolution.level_gain > 0 &&
      evolution.sigma >= evolution.promised - kLevelShortfall) {
    if (gain >= evolution.level_gain) return true;
    evolution.stop = StopReason::kLevelGain;
    return false;
  }
  if (outer == 0) return true;
  const double lighter = evolution.metric_scale / 3;
  if (gain < 10 * options.min_sigma_gain &&
      lighter >= options.metric_continuation_floor * (1 - 1e-9)) {
    evolution.metric_scale = lighter;
    evolution.slow_outer_iterations = 0;
    return true;
  }
  evolution.slow_outer_iterations =
      gain < options.min_sigma_gain ? evolution.slow_outer_iterations + 1 : 0;
  if (evolution.slow_outer_iterations < 2) return true;
  evolution.stop = StopReason::kSlowGains;
  return false;
}

// What every outer iteration reads.
struct EvolutionInputs {
  const ShapeEnergy& energy;
  const std::vector<bool>& fixed;
  const FreeVertices& free;
  const ReconstructionOptions& options;
  Clock::time_point start;
  const ShapeSanityMeter* sanity;  // with a shape bound, else null
  Clock::time_point level_start;   // this mesh's solve's
};

// The time this mesh's evolution has left, from its pace so far and its
// gains: each outer iteration gaining the share of the one before that
// the last gained, until the stopping rule's gain. −1 without two gains.
double SecondsLeft(int outer, double gain, const EvolutionInputs& in,
                   const Evolution& evolution) {
  if (outer < 1 || !(evolution.last_gain > 0) || !(gain > 0)) return -1;
  const ReconstructionOptions& options = in.options;
  const bool level = evolution.level_gain > 0;
  const double threshold =
      level ? evolution.level_gain : options.min_sigma_gain;
  const int most = options.max_outer_iterations - outer - 1;
  int left = level ? 0 : 1;  // the one-level rule wants two slow ones
  if (!(threshold > 0)) {
    left = most;  // no gain ends it: the iteration limit does
  } else if (gain >= threshold) {
    const double shrink = std::clamp(gain / evolution.last_gain, 0.1, 0.9);
    const double more =
        std::ceil(std::log(threshold / gain) / std::log(shrink));
    left += static_cast<int>(std::min<double>(more, most));
  }
  left = std::max(0, std::min(left, most));
  return Seconds(in.level_start) / (outer + 1) * left;
}

// Ends outer iteration `outer` at the shape `x`, which scores `score`:
// keeps it unless σ fell, reports it, and says whether the evolution goes
// on.
bool EndOuterIteration(int outer, const Score& score,
                       const std::vector<double>& x, double cost,
                       const EvolutionInputs& in, Evolution& evolution,
                       ReconstructionReport& report,
                       SolveMonitor* defer_to = nullptr) {
  const ReconstructionOptions& options = in.options;
  const double sigma = score.overall.sigma();
  if (in.sanity != nullptr &&
      in.sanity->Worst(x.data()) > options.shape_bound) {
    report.stopped_at_shape_bound = true;
    evolution.stop = StopReason::kShapeBound;
    return false;  // never grow a spike: keep the best shape
  }
  // An outer iteration that lowers σ is not kept, but need not end the
  // evolution: it counts as one that gained nothing, and the next goes on
  // from it (σ scores against the original's areas what each solve fits
  // at its reference's, so a small dip is no sign of the end; ending at
  // the first cost the 44k-vertex ladder rung σ 0.95 where it reached 0.98).
  const double gain = sigma - evolution.sigma;
  evolution.current.positions = x;
  if (gain >= 0) KeepBest(score, x, evolution);
  report.sigma_per_outer_iteration.push_back(sigma);
  report.outer_iterations = outer + 1;
  report.metric_scale = evolution.metric_scale;
  report.metric_stiffening = evolution.stiffening;
  report.max_metric_stiffening_reached =
      std::max(report.max_metric_stiffening_reached, evolution.stiffening);
  Stiffen(options, report, evolution);
  if (options.progress) {
    ProgressEvent event;
    event.outer = true;
    event.outer_iteration = outer;
    event.cost = cost;
    event.sigma = sigma;
    event.seconds = Seconds(in.start);
    event.seconds_left = SecondsLeft(outer, gain, in, evolution);
    if (defer_to != nullptr)
      defer_to->Defer(event);
    else
      options.progress(event);
  }
  evolution.last_gain = gain;
  return KeepEvolving(outer, gain, options, evolution);
}

// The problem on the current shape; for the first, its bookkeeping too:
// the energy before, the factorization's plan and the memory check.
OuterProblem StartProblem(int outer, const EvolutionInputs& in,
                          Evolution& evolution, ReconstructionReport& report) {
  OuterProblem problem = BuildProblem(in.energy, evolution.current, in.fixed,
                                      MetricScale(evolution), in.options);
  if (outer == 0 && !evolution.planned) {
    report.energy_before = TermCosts(*problem.problem, problem.terms);
    evolution.elimination_positions =
        PlanFactorization(problem, in.free, in.options, report);
    evolution.planned = true;
  }
  return problem;
}

bool OuterIteration(int outer, const EvolutionInputs& in, Evolution& evolution,
                    ReconstructionReport& report) {
  OuterProblem problem = StartProblem(outer, in, evolution, report);
  SolveMonitor monitor(in.options, outer, in.start,
                       *problem.terms.guard_refusals, report);
  const ceres::Solver::Summary summary =
      Solve(outer, problem, in.free, in.options, monitor, evolution, report);
  const bool go_on =
      EndOuterIteration(outer, ScoreOf(outer, in.energy, problem), problem.x,
                        summary.final_cost, in, evolution, report);
  report.energy_after = TermCosts(*problem.problem, problem.terms);
  return go_on;
}

double TotalCost(ceres::Problem& problem) {
  double cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                   nullptr);
  return cost;
}

// Outer iterations from `outer` on in one solve (single_solve); moves
// `outer` past the last one. Returns true when the evolution needs a new
// problem to go on (other hinge barriers).
bool EvolveInOneSolve(int& outer, const EvolutionInputs& in,
                      Evolution& evolution, ReconstructionReport& report) {
  const ReconstructionOptions& options = in.options;
  OuterProblem problem = StartProblem(outer, in, evolution, report);
  SolveMonitor monitor(options, outer, in.start, *problem.terms.guard_refusals,
                       report, problem.resets.get());
  // The start is the last shape, valid by construction: only an energy
  // that overflows fails there.
  const double start_cost = TotalCost(*problem.problem);
  if (!std::isfinite(start_cost)) throw NotFiniteAtStart(outer);
  problem.resets->StartAt(start_cost);
  int iteration_at_reset = 0;
  auto end_outer = [&](int iteration, bool inside) {
    report.lm_iterations_per_outer_iteration.push_back(iteration -
                                                       iteration_at_reset);
    iteration_at_reset = iteration;
    const bool go_on =
        EndOuterIteration(outer, ScoreOf(outer, in.energy, problem), problem.x,
                          monitor.last_accepted_cost(), in, evolution, report,
                          inside ? &monitor : nullptr);
    ++outer;
    if (go_on && outer >= options.max_outer_iterations)
      evolution.stop = StopReason::kOuterIterationLimit;
    return go_on && outer < options.max_outer_iterations &&
           !(options.interrupted && options.interrupted());
  };
  // The reset comes inside the accepted step's iteration, before the
  // monitor sees it.
  problem.resets->set_end_outer([&] {
    return ResetDecision{end_outer(monitor.last_iteration() + 1, true),
                         MetricScale(evolution)};
  });
  if (evolution.stiffening < options.max_metric_stiffening)
    monitor.StopAtRefusal();
  Solve(outer, problem, in.free, options, monitor, evolution, report);
  problem.resets->RethrowAnyError();
  if (monitor.stopped_at_refusal()) {
    // The same point again, with a stiffer metric term.
    Stiffen(options, report, evolution);
    report.energy_after = TermCosts(*problem.problem, problem.terms);
    return problem.resets->accepted_since_reset() == 0 ||
           end_outer(monitor.last_iteration(), false);
  }
  // Ended by Ceres itself: Eq. 14's gradient test, or its own tests.
  if (!problem.resets->finished())
    evolution.stop =
        monitor.converged() ? StopReason::kConverged : StopReason::kSolverEnded;
  // Steps after the last reset end one more outer iteration.
  if (!problem.resets->finished() && problem.resets->accepted_since_reset() > 0)
    end_outer(monitor.last_iteration(), false);
  report.energy_after = TermCosts(*problem.problem, problem.terms);
  return problem.resets->restart();
}

}  // namespace

MultiScaleTargets FixedTargetsOf(const Mesh& mesh,
                                 const MultiScaleTargets& targets,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options) {
  if (options.fixed_targets == FixedTargets::kEdited ||
      std::none_of(fixed.begin(), fixed.end(), [](bool f) { return f; }))
    return targets;
  if (static_cast<int>(fixed.size()) != mesh.num_vertices())
    throw InvalidInputError("fixed targets: " + std::to_string(fixed.size()) +
                            " fixed flags for " +
                            std::to_string(mesh.num_vertices()) + " vertices");
  const MeshTopology topology = BuildTopology(mesh);
  MultiScaleTargets kept = targets;
  for (TargetField& t : kept) {
    const CurvatureField original = ComputeCurvatureField(
        mesh, topology,
        BuildRegions(mesh, topology, t.radius, options.region_reach),
        options.principal_rule);
    if (t.size() != mesh.num_vertices() ||
        static_cast<int>(t.k2.size()) != mesh.num_vertices())
      continue;  // ShapeEnergy refuses them
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (!fixed[v]) continue;
      t.k1[v] = original.k1[v];
      t.k2[v] = original.k2[v];
    }
  }
  return kept;
}

namespace {

// How a level of a solve on several levels starts, and what it hands on.
struct LevelStart {
  // The coarser level's solution carried to this one (3 doubles per
  // vertex, the fixed ones where they are).
  const std::vector<double>* positions = nullptr;
  double level_gain = 0;     // ReconstructionOptions::level_sigma_gain
  double trust_radius = 0;   // in: the coarser level's last; out: this one's
  double stiffening = 1;     // likewise, the metric's (max_metric_stiffening)
  double carried_sigma = 0;  // out: σ of `positions`
  // The σ the coarser level reached, which this one should come near.
  double promised_sigma = -std::numeric_limits<double>::infinity();
  // Start at `positions` even when their σ < 0 (see SolveOnLevels).
  bool keep_any_start = false;
  bool kept = false;    // out: whether the level started at `positions`
  int pulled_back = 0;  // vertices PullBackToValid moved in `positions`
  int smoothed = 0;     // rounds SmoothCarriedShape added to `positions`
};

// The evolution's start: the mesh, or on a level of several the carried
// shape, with what the coarser level hands on.
Evolution StartEvolution(const ShapeEnergy& energy,
                         const ReconstructionOptions& options,
                         LevelStart* level) {
  Evolution evolution;
  evolution.current = energy.mesh();
  evolution.sigma_per_scale.assign(energy.targets().size(), 0);
  evolution.radius = options.initial_trust_radius;
  if (level == nullptr) return evolution;
  evolution.promised = level->promised_sigma;
  evolution.level_gain = level->level_gain;
  evolution.stiffening = level->stiffening;
  if (level->trust_radius > 0)
    evolution.radius = std::min(level->trust_radius, evolution.radius);
  // A start that meets the targets worse than the mesh itself (σ < 0) is
  // no start, unless the level keeps any start.
  const std::vector<double>* start = level->positions;
  if (start == nullptr) return evolution;
  const Score score = energy.Evaluate(start->data());
  level->carried_sigma = score.overall.sigma();
  if (score.overall.sigma() >= 0 ||
      (level->keep_any_start && std::isfinite(score.overall.sigma()))) {
    evolution.current.positions = *start;
    level->kept = true;
    KeepBest(score, *start, evolution);
  }
  return evolution;
}

// The metric evolution on one mesh (`energy`'s), from its own shape or,
// on a level of several, from `level->positions`.
ReconstructionResult SolveLevel(const ShapeEnergy& energy,
                                const std::vector<bool>& fixed,
                                const ReconstructionOptions& options,
                                Clock::time_point started,
                                LevelStart* level = nullptr) {
  const Clock::time_point level_start = Clock::now();
  const Mesh& mesh = energy.mesh();
  const FreeVertices free = FindFreeVertices(energy.referenced(), fixed);
  if (free.count == 0)
    throw InvalidInputError(
        "reconstruction: every vertex is fixed; there is nothing to solve");

  ReconstructionReport report;
  report.sigma_bound =
      energy.BestScore(fixed, &report.unreachable_targets).overall.sigma();
  Evolution evolution = StartEvolution(energy, options, level);
  report.initial_sigma = evolution.sigma;
  auto interrupted = [&options] {
    return options.interrupted && options.interrupted();
  };
  const ShapeSanityMeter sanity(mesh, energy.topology());
  const EvolutionInputs in{
      energy,     fixed,   free,
      options,    started, options.shape_bound > 0 ? &sanity : nullptr,
      level_start};
  if (options.single_solve) {
    int outer = 0;
    while (outer < options.max_outer_iterations && !interrupted() &&
           EvolveInOneSolve(outer, in, evolution, report)) {
    }
  } else {
    for (int outer = 0; outer < options.max_outer_iterations && !interrupted();
         ++outer)
      if (!OuterIteration(outer, in, evolution, report)) break;
  }
  report.interrupted = interrupted();
  if (report.interrupted) evolution.stop = StopReason::kInterrupted;
  report.stop_reason = evolution.stop;
  evolution.current.positions =
      evolution.best.empty() ? mesh.positions : std::move(evolution.best);

  CountBadFaces(energy, evolution.current, &report.flipped_faces,
                &report.degenerate_faces);
  if (report.flipped_faces > 0 || report.degenerate_faces > 0) {
    throw SolverError("the result has " + std::to_string(report.flipped_faces) +
                      " folded and " + std::to_string(report.degenerate_faces) +
                      " degenerate faces");
  }
  report.sigma = evolution.sigma;
  report.sigma_per_scale = evolution.sigma_per_scale;
  if (level != nullptr) {
    level->trust_radius = evolution.radius;
    level->stiffening = evolution.stiffening;
  }
  MeasureShape(energy, evolution.current, free, sanity, report);
  report.total_seconds = Seconds(started);
  report.peak_memory_mb = PeakMemoryMb();
  return {std::move(evolution.current), report, energy.targets()};
}

// Outer iterations a finer level takes, its set-up included (three to
// four on the 339k bunny and the README's, measured): for the estimate of
// the time left.
constexpr double kFinerLevelOuterIterations = 4;

// The options of level `level` of `levels` (`vertices` vertices, started
// `level_start` seconds into the solve): its progress events say which
// level they are from, and their time left counts the finer levels
// (`finer`: their vertices), each at this level's pace per outer
// iteration scaled as an LM iteration's cost grows (n^1.16,
// docs/benchmarks.md).
ReconstructionOptions LevelOptions(const ReconstructionOptions& options,
                                   int level, int levels, int vertices,
                                   std::vector<int> finer, double level_start) {
  ReconstructionOptions level_options = options;
  if (options.progress)
    level_options.progress = [&options, level, levels, vertices, finer,
                              level_start](const ProgressEvent& event) {
      ProgressEvent told = event;
      told.level = level;
      told.levels = levels;
      told.level_vertices = vertices;
      if (told.outer && told.seconds_left >= 0) {
        const double pace =
            (told.seconds - level_start) / (told.outer_iteration + 1);
        for (int n : finer)
          told.seconds_left += kFinerLevelOuterIterations * pace *
                               std::pow(double(n) / vertices, 1.16);
      }
      options.progress(told);
    };
  return level_options;
}

// A coarse level's energy: its mesh, and targets that ask of each coarse
// vertex what `fine`'s ask of its cluster (CoarseTargets).
std::unique_ptr<ShapeEnergy> CoarseEnergy(
    const ShapeEnergy& fine, const Mesh& coarse,
    const std::vector<int>& cluster, const ReconstructionOptions& options) {
  const MeshTopology topology = BuildTopology(coarse);
  std::vector<CurvatureField> original;
  for (const TargetField& t : fine.targets())
    original.push_back(ComputeCurvatureField(
        coarse, topology,
        BuildRegions(coarse, topology, t.radius, options.region_reach),
        options.principal_rule));
  return std::make_unique<ShapeEnergy>(
      coarse,
      CoarseTargets(fine.targets(), fine.originals(), fine.areas(), cluster,
                    original),
      options);
}

// The work a level did, added to the report of the whole solve.
void AddWork(const ReconstructionReport& level, ReconstructionReport& total) {
  total.lm_iterations += level.lm_iterations;
  total.rejected_lm_steps += level.rejected_lm_steps;
  total.rejected_by_guard += level.rejected_by_guard;
  total.rejected_non_finite += level.rejected_non_finite;
  total.rejected_cost_increase += level.rejected_cost_increase;
  total.factorizations += level.factorizations;
  total.jacobian_evaluations += level.jacobian_evaluations;
  total.residual_evaluations += level.residual_evaluations;
  total.jacobian_seconds += level.jacobian_seconds;
  total.residual_seconds += level.residual_seconds;
  total.linear_solver_seconds += level.linear_solver_seconds;
  total.minimizer_seconds += level.minimizer_seconds;
}

LevelReport LevelOf(const ReconstructionReport& r, int vertices,
                    const LevelStart& start, Clock::time_point level_start) {
  LevelReport level;
  level.vertices = vertices;
  level.outer_iterations = r.outer_iterations;
  level.lm_iterations = r.lm_iterations;
  level.factorizations = r.factorizations;
  level.start_sigma = start.carried_sigma;
  level.start_kept = start.kept;
  level.pulled_back = start.pulled_back;
  level.carry_smoothing = start.smoothed;
  level.sigma = r.sigma;
  level.stop_reason = r.stop_reason;
  level.seconds = Seconds(level_start);
  level.estimated_memory_mb = r.estimated_memory_mb;
  level.linear_solver = r.linear_solver;
  return level;
}

// The hierarchy below the input: the coarse levels (finest first), each
// coarse vertex's input vertex, each input vertex's coarse vertex, and the
// fixed vertices of each level.
struct Hierarchy {
  std::vector<DecimatedMesh> levels;
  std::vector<std::vector<int>> input_vertex, cluster;
  std::vector<std::vector<bool>> fixed;
};

Hierarchy BuildHierarchy(const Mesh& mesh, const std::vector<bool>& fixed,
                         int count, const ReconstructionOptions& options) {
  Hierarchy h;
  try {
    h.levels = BuildLevels(mesh, LevelSizes(mesh.num_vertices(),
                                            options.coarsest_vertices, count));
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(
        std::string("reconstruction: the mesh cannot be decimated for a "
                    "solve on several levels (levels=1 solves it alone): ") +
        e.what());
  }
  for (std::size_t i = 0; i < h.levels.size(); ++i) {
    const DecimatedMesh& level = h.levels[i];
    std::vector<int> input_vertex = level.kept, cluster(mesh.num_vertices());
    std::vector<bool> level_fixed(level.kept.size());
    for (std::size_t c = 0; c < level.kept.size(); ++c) {
      if (i > 0) input_vertex[c] = h.input_vertex[i - 1][level.kept[c]];
      level_fixed[c] = fixed[input_vertex[c]];
    }
    for (int v = 0; v < mesh.num_vertices(); ++v)
      cluster[v] =
          i == 0 ? level.cluster[v] : level.cluster[h.cluster[i - 1][v]];
    h.input_vertex.push_back(std::move(input_vertex));
    h.cluster.push_back(std::move(cluster));
    h.fixed.push_back(std::move(level_fixed));
  }
  return h;
}

// The vertices of the levels finer than coarse level `i`, and the input's.
std::vector<int> FinerSizes(const Hierarchy& h, const Mesh& mesh, int i) {
  std::vector<int> finer;
  for (int j = i - 1; j >= 0; --j)
    finer.push_back(h.levels[j].mesh.num_vertices());
  finer.push_back(mesh.num_vertices());
  return finer;
}

// The coarse-to-fine solve (ReconstructionOptions::levels): each coarse
// level from the coarsest up, each starting where the coarser one's
// solution, carried to it, puts it; then the input from the finest coarse
// level's. Interrupted, the levels left are only carried down.
ReconstructionResult SolveOnLevels(const ShapeEnergy& fine,
                                   const std::vector<bool>& fixed, int count,
                                   const ReconstructionOptions& options,
                                   Clock::time_point started) {
  const Mesh& mesh = fine.mesh();
  const Hierarchy h = BuildHierarchy(mesh, fixed, count, options);
  count = static_cast<int>(h.levels.size()) + 1;
  ReconstructionReport work;
  std::vector<LevelReport> reports;
  std::vector<double> positions;  // where the next level starts
  // Each level starts at the trust radius the coarser one ended with: the
  // levels' problems are alike.
  double radius = 0;
  double promised = -std::numeric_limits<double>::infinity();
  double stiffening = 1;
  for (int i = count - 2; i >= 0; --i) {
    const Clock::time_point level_start = Clock::now();
    const Mesh& coarse = h.levels[i].mesh;
    std::vector<double> solved =
        positions.empty() ? coarse.positions : positions;
    if (!(options.interrupted && options.interrupted())) {
      const std::unique_ptr<ShapeEnergy> energy =
          CoarseEnergy(fine, coarse, h.cluster[i], options);
      LevelStart start;
      if (!positions.empty()) {
        start = {&positions, options.level_sigma_gain, radius};
        start.promised_sigma = promised;
        start.stiffening = stiffening;
        start.keep_any_start = true;
        start.smoothed = SmoothCarriedShape(*energy, h.fixed[i], positions);
        start.pulled_back = PullBackToValid(*energy, h.fixed[i], positions);
      }
      ReconstructionResult r = SolveLevel(
          *energy, h.fixed[i],
          LevelOptions(options, count - 2 - i, count, coarse.num_vertices(),
                       FinerSizes(h, mesh, i), Seconds(started)),
          started, &start);
      radius = start.trust_radius;
      stiffening = start.stiffening;
      promised = r.report.sigma;
      AddWork(r.report, work);
      reports.push_back(
          LevelOf(r.report, coarse.num_vertices(), start, level_start));
      solved = std::move(r.mesh.positions);
    }
    positions =
        i > 0 ? CarryDown(h.levels[i - 1].mesh,
                          BuildTopology(h.levels[i - 1].mesh), h.levels[i],
                          solved, h.fixed[i - 1])
              : CarryDown(mesh, fine.topology(), h.levels[0], solved, fixed);
  }
  const Clock::time_point level_start = Clock::now();
  LevelStart start{&positions, options.level_sigma_gain, radius};
  start.promised_sigma = promised;
  start.stiffening = stiffening;
  start.smoothed = SmoothCarriedShape(fine, fixed, positions);
  start.pulled_back = PullBackToValid(fine, fixed, positions);
  ReconstructionResult result =
      SolveLevel(fine, fixed,
                 LevelOptions(options, count - 1, count, mesh.num_vertices(),
                              {}, Seconds(started)),
                 started, &start);
  reports.push_back(
      LevelOf(result.report, mesh.num_vertices(), start, level_start));
  AddWork(work, result.report);
  result.report.levels = std::move(reports);
  return result;
}

// σ below this share of its bound is far from what the solve promised.
constexpr double kShortfallShare = 0.5;

std::string StopReasonText(StopReason reason) {
  switch (reason) {
    case StopReason::kSlowGains:
      return "two outer iterations in a row gained less than min_sigma_gain";
    case StopReason::kLevelGain:
      return "an outer iteration gained less than level_sigma_gain";
    case StopReason::kShapeBound:
      return "the next outer iteration passed the shape bound";
    case StopReason::kOuterIterationLimit:
      return "max_outer_iterations was reached";
    case StopReason::kConverged:
      return "the gradient vanished (Eq. 14)";
    case StopReason::kSolverEnded:
      return "the solver ended by its own tests (refused steps had shrunk "
             "the trust radius until the steps vanished, or its iteration "
             "limit)";
    case StopReason::kInterrupted:
      return "it was interrupted";
  }
  return "";
}

std::string Decimal(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

// ReconstructionReport::shortfall: empty when the result is near what the
// bound and the coarser levels promised.
std::string Shortfall(const ReconstructionReport& r) {
  std::string what;
  if (r.sigma < kShortfallShare * r.sigma_bound)
    what = "sigma " + Decimal(r.sigma) + " is below half of its bound " +
           Decimal(r.sigma_bound);
  for (std::size_t i = 1; i < r.levels.size() && what.empty(); ++i)
    if (r.levels[i].sigma < r.levels[i - 1].sigma - kLevelShortfall)
      what = "level " + std::to_string(i + 1) + " (" +
             std::to_string(r.levels[i].vertices) + " vertices) ended at " +
             "sigma " + Decimal(r.levels[i].sigma) + ", the coarser level at " +
             Decimal(r.levels[i - 1].sigma);
  if (what.empty()) return what;
  return what + "; " + std::to_string(r.rejected_lm_steps) + " of " +
         std::to_string(r.lm_iterations) + " LM steps were rejected (" +
         std::to_string(r.rejected_by_guard) + " by the fold guard, " +
         std::to_string(r.rejected_non_finite) + " not evaluable, " +
         std::to_string(r.rejected_cost_increase) +
         " raising the cost); the evolution ended because " +
         StopReasonText(r.stop_reason);
}

}  // namespace

ReconstructionResult Reconstruct(const Mesh& mesh,
                                 const MultiScaleTargets& given,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options) {
  const Clock::time_point start = Clock::now();
  CheckArguments(mesh, fixed, options);
  MultiScaleTargets targets = FixedTargetsOf(mesh, given, fixed, options);
  const ShapeEnergy energy(mesh, std::move(targets), options);
  const int levels = LevelCount(mesh.num_vertices(), options);
  ReconstructionResult result =
      levels <= 1 ? SolveLevel(energy, fixed, options, start)
                  : SolveOnLevels(energy, fixed, levels, options, start);
  ReconstructionReport& r = result.report;
  r.shortfall = Shortfall(r);
  r.stalled_by_triangles =
      r.sigma < kStalledShare * r.sigma_bound &&
      4 * (r.rejected_by_guard + r.rejected_non_finite) >= r.lm_iterations;
  return result;
}

}  // namespace cdsp
