#include "cdsp/solver/reconstruction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/solver/metric_evolution.h"
#include "cdsp/solver/multilevel.h"
#include "cdsp/solver/option_table.h"

namespace cdsp {
namespace {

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

SolveWork& SolveWork::operator+=(const SolveWork& other) {
  lm_iterations += other.lm_iterations;
  rejected_lm_steps += other.rejected_lm_steps;
  rejected_by_guard += other.rejected_by_guard;
  rejected_non_finite += other.rejected_non_finite;
  rejected_cost_increase += other.rejected_cost_increase;
  factorizations += other.factorizations;
  jacobian_evaluations += other.jacobian_evaluations;
  residual_evaluations += other.residual_evaluations;
  jacobian_seconds += other.jacobian_seconds;
  residual_seconds += other.residual_seconds;
  linear_solver_seconds += other.linear_solver_seconds;
  minimizer_seconds += other.minimizer_seconds;
  return *this;
}

ReconstructionResult Reconstruct(const Mesh& mesh,
                                 const MultiScaleTargets& given,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options) {
  const SolveClock::time_point start = SolveClock::now();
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
