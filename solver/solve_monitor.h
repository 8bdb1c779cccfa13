#ifndef CDSP_SOLVER_SOLVE_MONITOR_H_
#define CDSP_SOLVER_SOLVE_MONITOR_H_

// Watching one Ceres solve (internal to the solver): progress events, why
// each rejected step was rejected, the step limit and interrupts; and the
// work a solve adds to the report.

#include <ceres/ceres.h>

#include <atomic>
#include <chrono>

#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/reference_resets.h"

namespace cdsp {

/// The clock of a reconstruction's progress events and report.
using SolveClock = std::chrono::steady_clock;

inline double SecondsSince(SolveClock::time_point since) {
  return std::chrono::duration<double>(SolveClock::now() - since).count();
}

/// Watches one solve: reports progress, tells why each rejected step was
/// rejected, and ends the solve when interrupted or after the step limit.
class SolveMonitor : public ceres::IterationCallback {
 public:
  // `outer` is read at each iteration: a single solve moves it on.
  SolveMonitor(const ReconstructionOptions& options, const int& outer,
               SolveClock::time_point start,
               const std::atomic<int>& guard_refusals,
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
      const ceres::IterationSummary& summary) override;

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
  SolveClock::time_point start_;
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

/// Adds a finished solve's iterations, refusals, factorizations and
/// seconds to `report`.
void AddSolveStatistics(const ceres::Solver::Summary& summary,
                        const ReconstructionOptions& options,
                        ReconstructionReport& report);

}  // namespace cdsp

#endif  // CDSP_SOLVER_SOLVE_MONITOR_H_
