#include "cdsp/solver/report_json.h"

#include "cdsp/core/enum_names.h"

namespace cdsp {

nlohmann::ordered_json ReportToJson(const ReconstructionReport& r) {
  nlohmann::ordered_json j;
  j["sigma"] = r.sigma;
  j["sigma_per_scale"] = r.sigma_per_scale;
  j["initial_sigma"] = r.initial_sigma;
  j["sigma_per_outer_iteration"] = r.sigma_per_outer_iteration;
  j["sigma_bound"] = r.sigma_bound;
  j["unreachable_targets"] = r.unreachable_targets;
  j["outer_iterations"] = r.outer_iterations;
  j["lm_iterations"] = r.lm_iterations;
  j["lm_iterations_per_outer_iteration"] = r.lm_iterations_per_outer_iteration;
  j["rejected_lm_steps"] = r.rejected_lm_steps;
  j["rejected_by_guard"] = r.rejected_by_guard;
  j["rejected_non_finite"] = r.rejected_non_finite;
  j["rejected_cost_increase"] = r.rejected_cost_increase;
  j["factorizations"] = r.factorizations;
  j["jacobian_evaluations"] = r.jacobian_evaluations;
  j["residual_evaluations"] = r.residual_evaluations;
  j["unknowns"] = r.unknowns;
  j["jacobian_nonzeros"] = r.jacobian_nonzeros;
  j["factor_nonzeros"] = r.factor_nonzeros;
  j["fixed_vertices"] = r.fixed_vertices;
  j["free_vertices"] = r.free_vertices;
  for (const auto& [name, energy] : r.energy_before)
    j["energy_before"][name] = energy;
  for (const auto& [name, energy] : r.energy_after)
    j["energy_after"][name] = energy;
  j["angle_change_rms_degrees"] = r.angle_change_rms_degrees;
  j["angle_change_max_degrees"] = r.angle_change_max_degrees;
  j["smallest_angle_degrees"] = r.smallest_angle_degrees;
  j["sliver_faces"] = r.sliver_faces;
  j["max_displacement_relative"] = r.max_displacement_relative;
  j["flipped_faces"] = r.flipped_faces;
  j["degenerate_faces"] = r.degenerate_faces;
  j["jacobian_seconds"] = r.jacobian_seconds;
  j["residual_seconds"] = r.residual_seconds;
  j["linear_solver_seconds"] = r.linear_solver_seconds;
  j["minimizer_seconds"] = r.minimizer_seconds;
  j["total_seconds"] = r.total_seconds;
  j["peak_memory_mb"] = r.peak_memory_mb;
  j["estimated_memory_mb"] = r.estimated_memory_mb;
  j["interrupted"] = r.interrupted;
  return j;
}

nlohmann::ordered_json OptionsToJson(const ReconstructionOptions& o) {
  nlohmann::ordered_json j;
  j["metric"] = NameOf(o.metric);
  j["curvature_weight"] = o.curvature_weight;
  j["metric_weight"] = o.metric_weight;
  j["displacement_weight"] = o.displacement_weight;
  j["angle_barrier_weight"] = o.angle_barrier_weight;
  j["floor_angle_degrees"] = o.floor_angle_degrees;
  j["fold_guard"] = o.fold_guard;
  j["fold_angle_degrees"] = o.fold_angle_degrees;
  j["principal_rule"] = NameOf(o.principal_rule);
  j["jacobian"] = NameOf(o.jacobian);
  j["strategy"] = NameOf(o.strategy);
  j["max_outer_iterations"] = o.max_outer_iterations;
  j["min_sigma_gain"] = o.min_sigma_gain;
  j["max_lm_iterations"] = o.max_lm_iterations;
  j["max_lm_steps"] = o.max_lm_steps;
  j["initial_trust_radius"] = o.initial_trust_radius;
  j["carry_trust_radius"] = o.carry_trust_radius;
  j["epsilon"] = o.epsilon;
  j["threads"] = o.threads;
  j["memory_limit_mb"] = o.memory_limit_mb;
  j["ordering"] = NameOf(o.ordering);
  return j;
}

}  // namespace cdsp
