#include "cdsp/solver/report_json.h"

#include <string>
#include <type_traits>

#include "cdsp/core/enum_names.h"
#include "cdsp/core/errors.h"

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
  j["metric_scale"] = r.metric_scale;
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
  j["max_shape_change_relative"] = r.max_shape_change_relative;
  j["similarity_scale"] = r.similarity_scale;
  j["max_stretch_contrast"] = r.max_stretch_contrast;
  j["stretched_edges"] = r.stretched_edges;
  j["worst_stretch_vertex"] = r.worst_stretch_vertex;
  j["max_displacement_roughness"] = r.max_displacement_roughness;
  j["rough_vertices"] = r.rough_vertices;
  j["worst_roughness_vertex"] = r.worst_roughness_vertex;
  j["flagged_vertices"] = r.flagged_vertices;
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
  j["stopped_at_shape_bound"] = r.stopped_at_shape_bound;
  return j;
}

nlohmann::ordered_json OptionsToJson(const ReconstructionOptions& o) {
  nlohmann::ordered_json j;
  j["metric"] = NameOf(o.metric);
  j["curvature_areas"] = NameOf(o.curvature_areas);
  j["curvature_weight"] = o.curvature_weight;
  j["metric_weight"] = o.metric_weight;
  j["displacement_weight"] = o.displacement_weight;
  j["angle_barrier_weight"] = o.angle_barrier_weight;
  j["floor_angle_degrees"] = o.floor_angle_degrees;
  j["fold_guard"] = o.fold_guard;
  j["fold_angle_degrees"] = o.fold_angle_degrees;
  j["hinge_barrier_weight"] = o.hinge_barrier_weight;
  j["principal_rule"] = NameOf(o.principal_rule);
  j["region_reach"] = NameOf(o.region_reach);
  j["jacobian"] = NameOf(o.jacobian);
  j["strategy"] = NameOf(o.strategy);
  j["max_outer_iterations"] = o.max_outer_iterations;
  j["min_sigma_gain"] = o.min_sigma_gain;
  j["metric_continuation_floor"] = o.metric_continuation_floor;
  j["shape_bound"] = o.shape_bound;
  j["max_lm_iterations"] = o.max_lm_iterations;
  j["max_lm_steps"] = o.max_lm_steps;
  j["initial_trust_radius"] = o.initial_trust_radius;
  j["carry_trust_radius"] = o.carry_trust_radius;
  j["single_solve"] = o.single_solve;
  j["max_trust_radius"] = o.max_trust_radius;
  j["epsilon"] = o.epsilon;
  j["threads"] = o.threads;
  j["memory_limit_mb"] = o.memory_limit_mb;
  j["ordering"] = NameOf(o.ordering);
  return j;
}

namespace {

// Reads `value` into `field` when its JSON type fits the field's.
template <typename T>
void Read(const std::string& key, const nlohmann::json& value, T& field) {
  const bool fits = std::is_same_v<T, bool> ? value.is_boolean()
                    : std::is_integral_v<T> ? value.is_number_integer()
                                            : value.is_number();
  if (!fits)
    throw InvalidInputError("option " + key + ": expected " +
                            (std::is_same_v<T, bool> ? "true or false"
                             : std::is_integral_v<T> ? "a whole number"
                                                     : "a number") +
                            ", not " + value.dump());
  field = value.get<T>();
}

template <typename Enum>
void ReadName(const std::string& key, const nlohmann::json& value,
              Enum& field) {
  if (!value.is_string())
    throw InvalidInputError("option " + key + " must be " +
                            NameChoices<Enum>() + ", not " + value.dump());
  field = ParseName<Enum>(value.get<std::string>(), "option " + key);
}

}  // namespace

ReconstructionOptions OptionsFromJson(const nlohmann::json& changes,
                                      ReconstructionOptions o) {
  if (!changes.is_object())
    throw InvalidInputError("options must be an object of names and values");
  for (const auto& [key, value] : changes.items()) {
    if (key == "metric")
      ReadName(key, value, o.metric);
    else if (key == "curvature_areas")
      ReadName(key, value, o.curvature_areas);
    else if (key == "curvature_weight")
      Read(key, value, o.curvature_weight);
    else if (key == "metric_weight")
      Read(key, value, o.metric_weight);
    else if (key == "displacement_weight")
      Read(key, value, o.displacement_weight);
    else if (key == "angle_barrier_weight")
      Read(key, value, o.angle_barrier_weight);
    else if (key == "floor_angle_degrees")
      Read(key, value, o.floor_angle_degrees);
    else if (key == "fold_guard")
      Read(key, value, o.fold_guard);
    else if (key == "fold_angle_degrees")
      Read(key, value, o.fold_angle_degrees);
    else if (key == "hinge_barrier_weight")
      Read(key, value, o.hinge_barrier_weight);
    else if (key == "principal_rule")
      ReadName(key, value, o.principal_rule);
    else if (key == "region_reach")
      ReadName(key, value, o.region_reach);
    else if (key == "jacobian")
      ReadName(key, value, o.jacobian);
    else if (key == "strategy")
      ReadName(key, value, o.strategy);
    else if (key == "max_outer_iterations")
      Read(key, value, o.max_outer_iterations);
    else if (key == "min_sigma_gain")
      Read(key, value, o.min_sigma_gain);
    else if (key == "metric_continuation_floor")
      Read(key, value, o.metric_continuation_floor);
    else if (key == "shape_bound")
      Read(key, value, o.shape_bound);
    else if (key == "max_lm_iterations")
      Read(key, value, o.max_lm_iterations);
    else if (key == "max_lm_steps")
      Read(key, value, o.max_lm_steps);
    else if (key == "initial_trust_radius")
      Read(key, value, o.initial_trust_radius);
    else if (key == "carry_trust_radius")
      Read(key, value, o.carry_trust_radius);
    else if (key == "single_solve")
      Read(key, value, o.single_solve);
    else if (key == "max_trust_radius")
      Read(key, value, o.max_trust_radius);
    else if (key == "epsilon")
      Read(key, value, o.epsilon);
    else if (key == "threads")
      Read(key, value, o.threads);
    else if (key == "memory_limit_mb")
      Read(key, value, o.memory_limit_mb);
    else if (key == "ordering")
      ReadName(key, value, o.ordering);
    else
      throw InvalidInputError("no option '" + key + "' (the options are " +
                              "those of OptionsToJson)");
  }
  return o;
}

}  // namespace cdsp
