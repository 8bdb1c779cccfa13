#include "cdsp/curvature/edit_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void Scale(const EditRequest& r, const EditContext&, TargetField& t,
           const EditScope& scope) {
  ScaleCurvature(t, r.value("factor"), scope);
}

void Set(const EditRequest& r, const EditContext&, TargetField& t,
         const EditScope& scope) {
  SetCurvature(t, r.value("value"), scope);
}

void Negate(const EditRequest&, const EditContext&, TargetField& t,
            const EditScope& scope) {
  NegateCurvature(t, scope);
}

void Clamp(const EditRequest& r, const EditContext&, TargetField& t,
           const EditScope& scope) {
  ClampCurvature(t, r.value("min"), r.value("max"), scope);
}

void Enhance(const EditRequest& r, const EditContext&, TargetField& t,
             const EditScope& scope) {
  EnhanceFeatures(t, r.value("lambda"), scope);
}

void CrossScale(const EditRequest& r, const EditContext& c, TargetField& t,
                const EditScope& scope) {
  const double radius = r.value("coarse_scale") * c.one_ring;
  if (!(radius > t.radius))
    throw InvalidInputError(
        "cross_scale: the coarse scale must exceed the targets' scale");
  const RegionSet coarse = BuildRegions(c.mesh, c.topology, radius, c.reach);
  SetFromField(t, ComputeCurvatureField(c.mesh, c.topology, coarse, c.rule),
               scope);
}

// The bilateral edits' options and neighbourhoods, which reach 2 σ, where
// the spatial Gaussian is down to e⁻².
std::pair<BilateralOptions, RegionSet> BilateralSetup(const EditRequest& r,
                                                      const EditContext& c) {
  BilateralOptions options;
  options.spatial_sigma = r.value("spatial_sigma") * c.one_ring;
  options.range_sigma = r.value("range_sigma");  // 0: the median |H|
  options.iterations = static_cast<int>(r.value("filter_iterations"));
  return {options,
          BuildRegions(c.mesh, c.topology, 2 * options.spatial_sigma, c.reach)};
}

void Bilateral(const EditRequest& r, const EditContext& c, TargetField& t,
               const EditScope& scope) {
  const auto [options, neighbourhoods] = BilateralSetup(r, c);
  BilateralFilter(t, c.mesh, neighbourhoods, options, scope);
}

// The tensors' directions are those of the field at the targets' scale.
void TensorBilateral(const EditRequest& r, const EditContext& c, TargetField& t,
                     const EditScope& scope) {
  const auto [options, neighbourhoods] = BilateralSetup(r, c);
  const CurvatureField frames = ComputeCurvatureField(
      c.mesh, c.topology, BuildRegions(c.mesh, c.topology, t.radius, c.reach),
      c.rule);
  TensorBilateralFilter(t, frames, c.mesh, neighbourhoods, options, scope);
}

void Laplacian(const EditRequest& r, const EditContext& c, TargetField& t,
               const EditScope& scope) {
  LaplacianSmoothing(t, c.topology,
                     static_cast<int>(r.value("filter_iterations")), scope);
}

bool Accepts(EditValueKind kind, double x) {
  switch (kind) {
    case EditValueKind::kNumber:
      return std::isfinite(x);
    case EditValueKind::kBound:
      return !std::isnan(x);
    case EditValueKind::kPositive:
      return std::isfinite(x) && x > 0;
    case EditValueKind::kNonNegative:
      return std::isfinite(x) && x >= 0;
    case EditValueKind::kCount:
      return std::isfinite(x) && x >= 0 && x == std::floor(x) &&
             x <= std::numeric_limits<int>::max();
  }
  return false;
}

// "a, b or c"
std::string JoinNames(const std::vector<std::string>& names,
                      const std::string& last) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " " + last + " " : ", ";
    text += names[i];
  }
  return text;
}

// Table cells: a | inside would end the cell.
std::string Cell(const std::string& text) {
  std::string out;
  for (const char c : text)
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

const std::vector<EditParameter>& EditParameters() {
  static const std::vector<EditParameter> parameters = {
      {"factor", 1, EditValueKind::kNumber, "κ → factor κ"},
      {"value", 0, EditValueKind::kNumber, "κ → value"},
      {"min", -kInfinity, EditValueKind::kBound, "lower bound (-inf: none)"},
      {"max", kInfinity, EditValueKind::kBound, "upper bound (inf: none)"},
      {"lambda", 0.5, EditValueKind::kNumber,
       "gain λ: the dominant curvature κa moves away from 0 by "
       "λ (|κa| − |κb|)"},
      {"coarse_scale", 4, EditValueKind::kPositive,
       "the scale whose curvatures become the targets, in average one-ring "
       "radii"},
      {"spatial_sigma", 2, EditValueKind::kPositive,
       "spatial Gaussian width, in average one-ring radii (neighbourhoods "
       "reach twice as far)"},
      {"range_sigma", 0, EditValueKind::kNonNegative,
       "curvature Gaussian width (0: the median |H| of the targets, H the "
       "mean curvature)"},
      {"filter_iterations", 10, EditValueKind::kCount, "smoothing steps"},
  };
  return parameters;
}

const std::vector<EditDefinition>& EditDefinitions() {
  static const std::vector<EditDefinition> edits = {
      {"scale", "κ → factor κ", {"factor"}, Scale},
      {"set", "κ → value", {"value"}, Set},
      {"negate", "κ → −κ", {}, Negate},
      {"clamp", "κ → min(max(κ, min), max)", {"min", "max"}, Clamp},
      {"enhance",
       "feature enhancement: the curvature of larger magnitude grows",
       {"lambda"},
       Enhance},
      {"cross_scale",
       "κ → the curvatures measured at coarse_scale",
       {"coarse_scale"},
       CrossScale},
      {"bilateral",
       "bilateral filter of κ1 and κ2 (paper Eq. 15)",
       {"spatial_sigma", "range_sigma", "filter_iterations"},
       Bilateral},
      {"tensor_bilateral",
       "bilateral filter of the curvature tensors (Eq. 15's weights; no bias "
       "from noise)",
       {"spatial_sigma", "range_sigma", "filter_iterations"},
       TensorBilateral},
      {"laplacian",
       "each κ → the mean of its one-ring neighbours'",
       {"filter_iterations"},
       Laplacian},
  };
  return edits;
}

double EditRequest::value(const std::string& parameter) const {
  const auto given = values.find(parameter);
  if (given != values.end()) return given->second;
  const EditParameter* p = FindEditParameter(parameter);
  if (p == nullptr)
    throw InvalidInputError("no edit takes a parameter '" + parameter + "'");
  return p->default_value;
}

const EditDefinition& FindEdit(const std::string& name) {
  std::vector<std::string> names;
  for (const EditDefinition& edit : EditDefinitions()) {
    if (edit.name == name) return edit;
    names.push_back(edit.name);
  }
  throw InvalidInputError("the edit must be " + JoinNames(names, "or") +
                          ", not '" + name + "'");
}

const char* EditValueKindText(EditValueKind kind) {
  switch (kind) {
    case EditValueKind::kNumber:
      return "a finite number";
    case EditValueKind::kBound:
      return "a number or +-inf (no bound)";
    case EditValueKind::kPositive:
      return "a positive finite number";
    case EditValueKind::kNonNegative:
      return "a finite number >= 0";
    case EditValueKind::kCount:
      return "a whole number >= 0";
  }
  return "";
}

const EditParameter* FindEditParameter(const std::string& name) {
  for (const EditParameter& parameter : EditParameters())
    if (parameter.name == name) return &parameter;
  return nullptr;
}

void CheckEditRequest(const EditRequest& request) {
  const EditDefinition& edit = FindEdit(request.name);
  for (const auto& [name, x] : request.values) {
    const auto& taken = edit.parameters;
    if (std::find(taken.begin(), taken.end(), name) == taken.end())
      throw InvalidInputError(
          edit.name + " takes no parameter '" + name + "' (it takes " +
          (taken.empty() ? std::string("none") : JoinNames(taken, "and")) +
          ")");
    const EditParameter& parameter = *FindEditParameter(name);
    if (!Accepts(parameter.kind, x))
      throw InvalidInputError(edit.name + ": " + name + " must be " +
                              EditValueKindText(parameter.kind) + ", not " +
                              FormatNumber(x));
  }
}

void ApplyEdit(const EditRequest& request, const EditContext& context,
               TargetField& targets) {
  CheckEditRequest(request);
  const EditScope scope{
      request.which, request.selection.empty() ? nullptr : &request.selection};
  FindEdit(request.name).apply(request, context, targets, scope);
}

std::string EditTableMarkdown() {
  std::string text = "| edit | parameters | what it does |\n|---|---|---|\n";
  for (const EditDefinition& edit : EditDefinitions()) {
    std::vector<std::string> names;
    for (const std::string& name : edit.parameters)
      names.push_back("`" + name + "`");
    text += "| `" + edit.name + "` | " +
            (names.empty() ? std::string("none") : JoinNames(names, "and")) +
            " | " + Cell(edit.summary) + " |\n";
  }
  text += "\n| parameter | default | accepts | meaning |\n|---|---|---|---|\n";
  for (const EditParameter& p : EditParameters())
    text += "| `" + p.name + "` | " + FormatNumber(p.default_value) + " | " +
            EditValueKindText(p.kind) + " | " + Cell(p.help) + " |\n";
  return text;
}

}  // namespace cdsp
