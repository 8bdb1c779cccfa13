#include "cdsp/solver/solve_monitor.h"

#include <cmath>

namespace cdsp {

ceres::CallbackReturnType SolveMonitor::operator()(
    const ceres::IterationSummary& summary) {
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
    event.outer_iteration = has_deferred_ ? deferred_.outer_iteration : outer_;
    event.lm_iteration = summary.iteration;
    event.cost = cost;
    event.step_norm = summary.step_norm;
    event.seconds = SecondsSince(start_);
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

}  // namespace cdsp
