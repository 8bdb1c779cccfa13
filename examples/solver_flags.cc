#include "examples/solver_flags.h"

#include <gflags/gflags.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"
#include "examples/program_support.h"

namespace {
const cdsp::ReconstructionOptions kDefaults;
}  // namespace

DEFINE_string(metric, "conformal",
              "Metric term: conformal (angles) or isometric (lengths).");
DEFINE_string(curvature_areas, cdsp::NameOf(kDefaults.curvature_areas),
              "Areas that weigh the curvature residuals: input (the input's "
              "cells, as sigma weighs them) or reference (the evolving "
              "shape's, as in the paper).");
DEFINE_string(
    principal_rule, "tangent_plane",
    "How the principal curvatures are read from the tensor, for the targets "
    "and the fit: tangent_plane "
    "(continuous), normal_eigenvector or smallest_eigenvalue (the paper's).");
DEFINE_string(region_reach, cdsp::NameOf(kDefaults.region_reach),
              "How far regions at scales above 0 and the filters' "
              "neighbourhoods reach: euclidean (within the radius in space, "
              "the paper's) or geodesic (along the surface).");
DEFINE_double(curvature_weight, kDefaults.curvature_weight,
              "Weight of the curvature term.");
DEFINE_double(metric_weight, kDefaults.metric_weight,
              "Weight of the metric term (relative to the mesh's area).");
DEFINE_double(displacement_weight, kDefaults.displacement_weight,
              "Weight of the displacement term (relative to area and size).");
DEFINE_double(angle_barrier_weight, kDefaults.angle_barrier_weight,
              "Weight of the angle barrier that keeps triangles away from "
              "slivers (0: none).");
DEFINE_double(floor_angle, kDefaults.floor_angle_degrees,
              "Inner angle, in degrees, below which the angle barrier starts "
              "to cost (or the input's, if smaller).");
DEFINE_bool(fold_guard, kDefaults.fold_guard,
            "Refuse every trial step that folds two neighbouring faces more "
            "than --fold_angle apart.");
DEFINE_double(fold_angle, kDefaults.fold_angle_degrees,
              "Angle between neighbouring faces' normals, in degrees, that the "
              "fold guard refuses.");
DEFINE_double(hinge_barrier_weight, kDefaults.hinge_barrier_weight,
              "Weight of the hinge barrier, a smooth cost on edges bent "
              "within 30° of the fold limit (0: none).");
DEFINE_int32(outer_iterations, kDefaults.max_outer_iterations,
             "Most metric-evolution iterations.");
DEFINE_int32(lm_iterations, kDefaults.max_lm_iterations,
             "Most Levenberg-Marquardt iterations per outer iteration, "
             "rejected steps included.");
DEFINE_int32(lm_steps, kDefaults.max_lm_steps,
             "End each outer iteration after this many accepted "
             "Levenberg-Marquardt steps (0: at convergence, with "
             "--nosingle_solve).");
DEFINE_double(initial_trust_radius, kDefaults.initial_trust_radius,
              "Trust-region radius at the start of each solve (smaller: a more "
              "cautious first step).");
DEFINE_bool(carry_trust_radius, kDefaults.carry_trust_radius,
            "Start each solve after the first at the trust radius the previous "
            "one ended with.");
DEFINE_double(max_trust_radius, kDefaults.max_trust_radius,
              "The largest the trust-region radius may grow (on a noisy "
              "input: the initial radius).");
DEFINE_bool(single_solve, kDefaults.single_solve,
            "Run the metric evolution inside one Ceres solve, resetting the "
            "reference every --lm_steps accepted steps.");
DEFINE_string(strategy, "levenberg_marquardt",
              "Trust-region strategy: levenberg_marquardt or dogleg (re-uses a "
              "factorization after a rejected step).");
DEFINE_double(min_sigma_gain, kDefaults.min_sigma_gain,
              "Stop the metric evolution when an outer iteration gains less σ "
              "than this.");
DEFINE_double(shape_bound, kDefaults.shape_bound,
              "End the metric evolution, undoing the last outer iteration, "
              "when the shape's stretch contrast or displacement roughness "
              "against the input passes this (0: never).");
DEFINE_double(metric_continuation, kDefaults.metric_continuation_floor,
              "Continuation of the metric weight: where an outer iteration "
              "gains less than 10 × --min_sigma_gain, a third of the weight, "
              "down to --metric_weight times this (1: off).");
DEFINE_int32(threads, kDefaults.threads, "Threads (0: all cores).");
DEFINE_string(jacobian, "analytic", "Jacobians: analytic or numeric.");
DEFINE_string(ordering, "nested_dissection",
              "Elimination order of the sparse Cholesky factorization: "
              "nested_dissection (METIS) or "
              "solver_default (Ceres' minimum degree).");
DEFINE_double(memory_limit_mb, kDefaults.memory_limit_mb,
              "Refuse a solve estimated to need more memory than this, in MB "
              "(0: what the machine has available).");
DEFINE_bool(verbose, false, "Print every Levenberg-Marquardt iteration.");

namespace cdsp::program {
ReconstructionOptions SolverOptionsFromFlags() {
  ReconstructionOptions options;
  options.metric = ParseName<MetricTerm>(FLAGS_metric, "--metric");
  options.curvature_areas =
      ParseName<CurvatureAreas>(FLAGS_curvature_areas, "--curvature_areas");
  options.principal_rule =
      ParseName<PrincipalRule>(FLAGS_principal_rule, "--principal_rule");
  options.region_reach =
      ParseName<RegionReach>(FLAGS_region_reach, "--region_reach");
  options.jacobian = ParseName<JacobianMode>(FLAGS_jacobian, "--jacobian");
  options.ordering = ParseName<FillOrdering>(FLAGS_ordering, "--ordering");
  options.strategy = ParseName<StepStrategy>(FLAGS_strategy, "--strategy");
  auto require = [](bool ok, const std::string& message) {
    if (!ok) throw InvalidInputError(message);
  };
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"--curvature_weight",
                                       FLAGS_curvature_weight},
        {"--metric_weight", FLAGS_metric_weight},
        {"--displacement_weight", FLAGS_displacement_weight},
        {"--angle_barrier_weight", FLAGS_angle_barrier_weight},
        {"--hinge_barrier_weight", FLAGS_hinge_barrier_weight},
        {"--memory_limit_mb", FLAGS_memory_limit_mb}})
    require(value >= 0 && std::isfinite(value),
            std::string(name) + " must be a finite number, not negative (not " +
                FormatNumber(value) + ")");
  require(FLAGS_outer_iterations >= 1 && FLAGS_lm_iterations >= 1,
          "--outer_iterations and --lm_iterations must be at least 1");
  require(FLAGS_lm_steps >= 0, "--lm_steps must not be negative");
  require(FLAGS_initial_trust_radius > 0 &&
              std::isfinite(FLAGS_initial_trust_radius),
          "--initial_trust_radius must be a positive finite number, not " +
              FormatNumber(FLAGS_initial_trust_radius));
  require(FLAGS_floor_angle > 0 && FLAGS_floor_angle < 60,
          "--floor_angle must lie between 0 and 60 degrees, not " +
              FormatNumber(FLAGS_floor_angle));
  require(FLAGS_fold_angle > 0 && FLAGS_fold_angle < 180,
          "--fold_angle must lie between 0 and 180 degrees, not " +
              FormatNumber(FLAGS_fold_angle));
  require(FLAGS_metric_continuation > 0 && FLAGS_metric_continuation <= 1,
          "--metric_continuation must lie in (0, 1], not " +
              FormatNumber(FLAGS_metric_continuation));
  require(FLAGS_threads >= 0, "--threads must not be negative");
  options.memory_limit_mb = FLAGS_memory_limit_mb;
  options.curvature_weight = FLAGS_curvature_weight;
  options.metric_weight = FLAGS_metric_weight;
  options.displacement_weight = FLAGS_displacement_weight;
  options.angle_barrier_weight = FLAGS_angle_barrier_weight;
  options.floor_angle_degrees = FLAGS_floor_angle;
  options.carry_trust_radius = FLAGS_carry_trust_radius;
  options.max_trust_radius = FLAGS_max_trust_radius;
  options.single_solve = FLAGS_single_solve;
  options.fold_guard = FLAGS_fold_guard;
  options.fold_angle_degrees = FLAGS_fold_angle;
  options.hinge_barrier_weight = FLAGS_hinge_barrier_weight;
  options.max_outer_iterations = FLAGS_outer_iterations;
  options.max_lm_iterations = FLAGS_lm_iterations;
  options.max_lm_steps = FLAGS_lm_steps;
  options.initial_trust_radius = FLAGS_initial_trust_radius;
  options.min_sigma_gain = FLAGS_min_sigma_gain;
  options.metric_continuation_floor = FLAGS_metric_continuation;
  options.shape_bound = FLAGS_shape_bound;
  options.threads = FLAGS_threads;
  return options;
}

void PrintProgress(const ProgressEvent& e) {
  if (e.outer) {
    std::printf("outer %d: sigma %.4f, cost %.6g, %.1f s\n",
                e.outer_iteration + 1, e.sigma, e.cost, e.seconds);
  } else if (FLAGS_verbose) {
    std::printf("  lm %d: cost %.6g, step %.3g, %.1f s\n", e.lm_iteration,
                e.cost, e.step_norm, e.seconds);
  }
  std::fflush(stdout);
}

}  // namespace cdsp::program
