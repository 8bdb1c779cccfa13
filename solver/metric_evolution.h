#ifndef CDSP_SOLVER_METRIC_EVOLUTION_H_
#define CDSP_SOLVER_METRIC_EVOLUTION_H_

// The metric evolution on one mesh (internal to the solver, paper §4):
// outer iterations, each a Ceres solve from the last shape as the
// reference, until the stopping rule; the result and its report.

#include <limits>
#include <vector>

#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/shape_energy.h"
#include "cdsp/solver/solve_monitor.h"

namespace cdsp {

/// Below the coarser level's σ by more than this, a level is far from what
/// it was promised: the one-level stopping rule applies to it, and a result
/// that ends there says so (ReconstructionReport::shortfall).
constexpr double kLevelShortfall = 0.05;

/// How a level of a solve on several levels starts, and what it hands on.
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

/// The metric evolution on one mesh (`energy`'s), from its own shape or,
/// on a level of several, from `level->positions`.
ReconstructionResult SolveLevel(const ShapeEnergy& energy,
                                const std::vector<bool>& fixed,
                                const ReconstructionOptions& options,
                                SolveClock::time_point started,
                                LevelStart* level = nullptr);

}  // namespace cdsp

#endif  // CDSP_SOLVER_METRIC_EVOLUTION_H_
