#include "cdsp/solver/report_json.h"

#include <string>

#include "cdsp/core/enum_names.h"
#include "cdsp/core/errors.h"
#include "cdsp/solver/option_table.h"

namespace cdsp {

namespace {

nlohmann::ordered_json LevelJson(const LevelReport& level) {
  return {{"vertices", level.vertices},
          {"outer_iterations", level.outer_iterations},
          {"lm_iterations", level.lm_iterations},
          {"factorizations", level.factorizations},
          {"start_sigma", level.start_sigma},
          {"start_kept", level.start_kept},
          {"pulled_back", level.pulled_back},
          {"carry_smoothing", level.carry_smoothing},
          {"sigma", level.sigma},
          {"stop_reason", NameOf(level.stop_reason)},
          {"seconds", level.seconds},
          {"estimated_memory_mb", level.estimated_memory_mb},
          {"linear_solver", NameOf(level.linear_solver)}};
}

}  // namespace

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
  j["metric_stiffening"] = r.metric_stiffening;
  j["max_metric_stiffening_reached"] = r.max_metric_stiffening_reached;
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
  j["linear_solver"] = NameOf(r.linear_solver);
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
  j["new_creases"] = r.new_creases;
  j["new_crease_share"] = r.new_crease_share;
  j["max_bend_growth_degrees"] = r.max_bend_growth_degrees;
  j["worst_bend_vertex"] = r.worst_bend_vertex;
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
  j["stop_reason"] = NameOf(r.stop_reason);
  j["shortfall"] = r.shortfall;
  j["stalled_by_triangles"] = r.stalled_by_triangles;
  if (!r.levels.empty()) {
    j["levels"] = nlohmann::ordered_json::array();
    for (const LevelReport& level : r.levels)
      j["levels"].push_back(LevelJson(level));
  }
  return j;
}

nlohmann::ordered_json OptionsToJson(const ReconstructionOptions& o) {
  nlohmann::ordered_json j;
  for (const OptionDefinition& option : OptionDefinitions())
    j[option.name] = option.get(o);
  return j;
}

ReconstructionOptions OptionsFromJson(const nlohmann::json& changes,
                                      ReconstructionOptions o) {
  if (!changes.is_object())
    throw InvalidInputError("options must be an object of names and values");
  for (const auto& [key, value] : changes.items()) {
    const OptionDefinition* option = FindOption(key);
    if (option == nullptr || option->name != key)
      throw InvalidInputError("no option '" + key + "' (the options are " +
                              "those of OptionsToJson)");
    option->set(o, CheckedValue(*option, value, "option " + key));
  }
  return o;
}

}  // namespace cdsp
