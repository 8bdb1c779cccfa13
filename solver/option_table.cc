#include "cdsp/solver/option_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "cdsp/core/enum_names.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"
#include "cdsp/solver/energy_terms.h"

namespace cdsp {
namespace {

// What the options' values may be, as a predicate and in words.
struct Accepts {
  const char* words;
  bool (*ok)(double);
};

constexpr Accepts kAnyFinite{"a finite number",
                             [](double x) { return std::isfinite(x); }};
constexpr Accepts kNonNegative{
    "a finite number ≥ 0", [](double x) { return x >= 0 && std::isfinite(x); }};
constexpr Accepts kPositive{"a finite number > 0",
                            [](double x) { return x > 0 && std::isfinite(x); }};
constexpr Accepts kAtLeastOne{"a whole number ≥ 1",
                              [](double x) { return x >= 1; }};
constexpr Accepts kCount{"a whole number ≥ 0", [](double x) { return x >= 0; }};

template <typename Owner>
constexpr bool kEnergy = std::is_same_v<Owner, ShapeEnergyOptions>;

// A number, whole number or switch member of ShapeEnergyOptions or
// ReconstructionOptions.
template <typename Owner, typename T>
OptionDefinition Value(const char* name, T Owner::*member, Accepts accepts,
                       const char* help,
                       std::vector<std::string> aliases = {}) {
  OptionDefinition o;
  o.name = name;
  o.aliases = std::move(aliases);
  o.kind = std::is_same_v<T, bool> ? OptionKind::kSwitch
           : std::is_integral_v<T> ? OptionKind::kWhole
                                   : OptionKind::kNumber;
  o.accepted = std::is_same_v<T, bool> ? "true or false" : accepts.words;
  o.help = help;
  o.energy = kEnergy<Owner>;
  o.get = [member](const ReconstructionOptions& options) {
    return nlohmann::json(static_cast<const Owner&>(options).*member);
  };
  o.set = [member](ReconstructionOptions& options, const nlohmann::json& v) {
    static_cast<Owner&>(options).*member = v.get<T>();
  };
  const auto ok = accepts.ok;
  o.accepts = [ok](const nlohmann::json& v) {
    return std::is_same_v<T, bool> || ok(v.get<double>());
  };
  return o;
}

constexpr Accepts kAnySwitch{"", nullptr};

// A member named by EnumNames.
template <typename Owner, typename Enum>
OptionDefinition Choice(const char* name, Enum Owner::*member,
                        const char* help) {
  OptionDefinition o;
  o.name = name;
  o.kind = OptionKind::kChoice;
  for (const auto& entry : EnumNames<Enum>::kTable)
    o.choices.push_back(entry.second);
  o.accepted = NameChoices<Enum>();
  o.help = help;
  o.energy = kEnergy<Owner>;
  o.get = [member](const ReconstructionOptions& options) {
    return nlohmann::json(NameOf(static_cast<const Owner&>(options).*member));
  };
  o.set = [member, name](ReconstructionOptions& options,
                         const nlohmann::json& v) {
    static_cast<Owner&>(options).*member =
        ParseName<Enum>(v.get<std::string>(), name);
  };
  o.accepts = [](const nlohmann::json&) { return true; };
  return o;
}

using E = ShapeEnergyOptions;
using R = ReconstructionOptions;

// The energy's options (ShapeEnergyOptions) but the terms' weights.
std::vector<OptionDefinition> EnergyRows() {
  return {
      Choice("metric", &E::metric,
             "Metric term: conformal (angles) or isometric (lengths)."),
      Choice("curvature_areas", &E::curvature_areas,
             "Areas that weigh the curvature residuals: input (the input's "
             "cells, as sigma weighs them) or reference (the evolving shape's, "
             "as in the paper)."),
      Value("floor_angle_degrees", &E::floor_angle_degrees,
            {"a number in (0, 60)", [](double x) { return x > 0 && x < 60; }},
            "Inner angle, in degrees, below which the angle barrier starts to "
            "cost (or the input's, if smaller).",
            {"floor_angle"}),
      Value("fold_guard", &E::fold_guard, kAnySwitch,
            "Refuse every trial step that folds two neighbouring faces more "
            "than fold_angle_degrees apart."),
      Value("fold_angle_degrees", &E::fold_angle_degrees,
            {"a number in (0, 180)", [](double x) { return x > 0 && x < 180; }},
            "Angle between neighbouring faces' normals, in degrees, that the "
            "fold guard refuses.",
            {"fold_angle"}),
      Value("crease_barrier", &E::crease_barrier, kAnySwitch,
            "Keep every edge from bending into a new crease (40 degrees "
            "past its input bend and past 50) with a hinge barrier."),
      Choice("principal_rule", &E::principal_rule, kPrincipalRuleHelp),
      Choice("region_reach", &E::region_reach, kRegionReachHelp),
      Choice("jacobian", &E::jacobian, "Jacobians: analytic or numeric."),
  };
}

// The solve on several levels' (docs/solver.md, "Levels").
std::vector<OptionDefinition> LevelRows() {
  return {
      Value("levels", &R::levels, kCount,
            "Meshes the solve runs on, coarse to fine (1: the input alone; "
            "0: one up to single_level_vertices, above that as many as bring "
            "the coarsest to coarsest_vertices, at most 8 times fewer "
            "vertices per level)."),
      Value("single_level_vertices", &R::single_level_vertices, kCount,
            "With levels=0, meshes up to this many vertices are solved on "
            "one level."),
      Value("coarsest_vertices", &R::coarsest_vertices,
            {"a whole number ≥ 100", [](double x) { return x >= 100; }},
            "Vertices of the coarsest level of a solve on several levels."),
      Value("level_sigma_gain", &R::level_sigma_gain,
            {"a number in (0, 1)", [](double x) { return x > 0 && x < 1; }},
            "On several levels, end each level above the coarsest at its "
            "first outer iteration that gains less sigma than this."),
  };
}

// The metric evolution's and each of its solves'.
std::vector<OptionDefinition> EvolutionRows() {
  return {
      Choice("strategy", &R::strategy,
             "Trust-region strategy: levenberg_marquardt or dogleg (re-uses a "
             "factorization after a rejected step)."),
      Value("max_outer_iterations", &R::max_outer_iterations, kAtLeastOne,
            "Most metric-evolution iterations.", {"outer_iterations"}),
      Value("min_sigma_gain", &R::min_sigma_gain, kAnyFinite,
            "Stop the metric evolution when an outer iteration gains less "
            "sigma than this."),
      Value("metric_continuation_floor", &R::metric_continuation_floor,
            {"a number in (0, 1]", [](double x) { return x > 0 && x <= 1; }},
            "Continuation of the metric weight: where an outer iteration "
            "gains less than 10 × min_sigma_gain, a third of the weight, down "
            "to metric_weight times this (1: off).",
            {"metric_continuation"}),
      Value("max_metric_stiffening", &R::max_metric_stiffening,
            {"a finite number ≥ 1",
             [](double x) { return x >= 1 && std::isfinite(x); }},
            "After an outer iteration with a refused step (a fold or a "
            "sliver), the metric weight triples, up to metric_weight times "
            "this; after one without, it falls by √2, down to metric_weight "
            "(1: off)."),
      Value("shape_bound", &R::shape_bound,
            {"0 or a finite number > 1",
             [](double x) { return x == 0 || (x > 1 && std::isfinite(x)); }},
            "End the metric evolution, undoing the last outer iteration, when "
            "the shape's stretch contrast or displacement roughness against "
            "the input passes this (0: never)."),
      Value("max_lm_iterations", &R::max_lm_iterations, kAtLeastOne,
            "Most Levenberg-Marquardt iterations per outer iteration, "
            "rejected steps included.",
            {"lm_iterations"}),
      Value("max_lm_steps", &R::max_lm_steps, kCount,
            "End each outer iteration after this many accepted "
            "Levenberg-Marquardt steps (0: at convergence, without "
            "single_solve).",
            {"lm_steps"}),
      Value("initial_trust_radius", &R::initial_trust_radius, kPositive,
            "Trust-region radius at the start of each solve (smaller: a more "
            "cautious first step)."),
      Value("carry_trust_radius", &R::carry_trust_radius, kAnySwitch,
            "Start each solve after the first at the trust radius the "
            "previous one ended with."),
      Value("single_solve", &R::single_solve, kAnySwitch,
            "Run the metric evolution inside one Ceres solve, resetting the "
            "reference every max_lm_steps accepted steps."),
      Value("max_trust_radius", &R::max_trust_radius, kPositive,
            "The largest the trust-region radius may grow, at least "
            "initial_trust_radius (on a noisy input: the initial radius)."),
      Value("epsilon", &R::epsilon, kPositive,
            "Tolerance of each solve's convergence test (Eq. 14)."),
      Value("threads", &R::threads, kCount, "Threads (0: all cores)."),
      Value("memory_limit_mb", &R::memory_limit_mb, kNonNegative,
            "Refuse a solve estimated to need more memory than this, in MB "
            "(0: what the machine has available)."),
      Choice("linear_solver", &R::linear_solver,
             "The steps' linear solver: sparse_cholesky (CHOLMOD, exact "
             "steps), cgnr (conjugate gradients, inexact steps, no "
             "factor's memory), or auto (sparse_cholesky where its memory "
             "estimate fits memory_limit_mb, or half the machine's memory "
             "without one, else cgnr; chosen per level)."),
      Value("max_cg_iterations", &R::max_cg_iterations, kAtLeastOne,
            "Most conjugate-gradient iterations per step (with cgnr)."),
      Choice("ordering", &R::ordering,
             "Elimination order of the sparse Cholesky factorization: "
             "nested_dissection (METIS) or solver_default (Ceres' minimum "
             "degree)."),
  };
}

// ReconstructionOptions' own: the fixed vertices' targets, the levels,
// then the evolution.
std::vector<OptionDefinition> SolverRows() {
  std::vector<OptionDefinition> rows{Choice(
      "fixed_targets", &R::fixed_targets,
      "The fixed vertices' targets: original (their own curvatures: the edit "
      "asks nothing of what is held) or edited (as the edit gives them; "
      "sigma's bound is then below 1).")};
  for (OptionDefinition& row : LevelRows()) rows.push_back(std::move(row));
  for (OptionDefinition& row : EvolutionRows()) rows.push_back(std::move(row));
  return rows;
}

// The energy's options, each term's weight (EnergyTerm::weight_option)
// after the metric and the curvature areas in the terms' order, then the
// solver's.
std::vector<OptionDefinition> MakeTable() {
  std::vector<OptionDefinition> table = EnergyRows();
  std::vector<OptionDefinition> weights;
  for (const auto& term : EnergyTermList()) {
    const EnergyTerm::WeightOption w = term->weight_option();
    if (w.name != nullptr)
      weights.push_back(Value(w.name, w.member, kNonNegative, w.help));
  }
  table.insert(table.begin() + 2, weights.begin(), weights.end());
  for (OptionDefinition& row : SolverRows()) table.push_back(std::move(row));
  return table;
}

std::string Shown(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) return FormatNumber(value.get<double>());
  return value.dump();
}

}  // namespace

const std::vector<OptionDefinition>& OptionDefinitions() {
  static const std::vector<OptionDefinition> kTable = MakeTable();
  return kTable;
}

const OptionDefinition* FindOption(const std::string& name) {
  for (const OptionDefinition& o : OptionDefinitions()) {
    if (o.name == name) return &o;
    for (const std::string& alias : o.aliases)
      if (alias == name) return &o;
  }
  return nullptr;
}

nlohmann::json CheckedValue(const OptionDefinition& option,
                            const nlohmann::json& value,
                            const std::string& source) {
  const bool fits = option.kind == OptionKind::kSwitch ? value.is_boolean()
                    : option.kind == OptionKind::kWhole
                        ? value.is_number_integer()
                    : option.kind == OptionKind::kNumber ? value.is_number()
                                                         : value.is_string();
  if (!fits || !option.accepts(value) ||
      (option.kind == OptionKind::kChoice &&
       std::find(option.choices.begin(), option.choices.end(),
                 value.get<std::string>()) == option.choices.end()))
    throw InvalidInputError(
        source + " must be " + option.accepted + ", not " +
        (value.is_string() ? "'" + Shown(value) + "'" : Shown(value)));
  return value;
}

void CheckEnergyOptions(const ShapeEnergyOptions& options) {
  ReconstructionOptions all;
  static_cast<ShapeEnergyOptions&>(all) = options;
  for (const OptionDefinition& o : OptionDefinitions())
    if (o.energy) CheckedValue(o, o.get(all), "shape energy: option " + o.name);
}

void CheckOptions(const ReconstructionOptions& options) {
  for (const OptionDefinition& o : OptionDefinitions())
    CheckedValue(o, o.get(options), "reconstruction: option " + o.name);
}

std::string OptionTableMarkdown() {
  const ReconstructionOptions defaults;
  std::ostringstream text;
  text << "| option | default | accepts | what it does |\n"
       << "|---|---|---|---|\n";
  for (const OptionDefinition& o : OptionDefinitions()) {
    text << "| `" << o.name << "`";
    for (const std::string& alias : o.aliases) text << " (`--" << alias << "`)";
    text << " | " << Shown(o.get(defaults)) << " | " << o.accepted << " | "
         << o.help << " |\n";
  }
  return text.str();
}

}  // namespace cdsp
