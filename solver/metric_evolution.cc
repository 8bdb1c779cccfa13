#include "cdsp/solver/metric_evolution.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "cdsp/core/shape_sanity.h"
#include "cdsp/solver/process_memory.h"
#include "cdsp/solver/reference_resets.h"
#include "cdsp/solver/result_measures.h"
#include "cdsp/solver/solve_setup.h"

namespace cdsp {
namespace {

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
  SolveClock::time_point start;
  const ShapeSanityMeter* sanity;      // with a shape bound, else null
  SolveClock::time_point level_start;  // this mesh's solve's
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
  return SecondsSince(in.level_start) / (outer + 1) * left;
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
    event.seconds = SecondsSince(in.start);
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

// One outer iteration: a solve from `evolution.current` as the reference.
// Returns false when the metric evolution should stop.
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

}  // namespace

ReconstructionResult SolveLevel(const ShapeEnergy& energy,
                                const std::vector<bool>& fixed,
                                const ReconstructionOptions& options,
                                SolveClock::time_point started,
                                LevelStart* level) {
  const SolveClock::time_point level_start = SolveClock::now();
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
  report.total_seconds = SecondsSince(started);
  report.peak_memory_mb = PeakMemoryMb();
  return {std::move(evolution.current), report, energy.targets()};
}

}  // namespace cdsp
