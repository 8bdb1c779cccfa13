#include "examples/edit_description.h"

#include <cmath>

#include "cdsp/core/errors.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/render/curvature_plots.h"

namespace cdsp::program {

Which ParseWhich(const std::string& text, const std::string& where) {
  if (text == "k1") return Which::kK1;
  if (text == "k2") return Which::kK2;
  if (text == "both") return Which::kBoth;
  throw InvalidInputError(where + " must be k1, k2 or both, not '" + text +
                          "'");
}

void ApplyEdit(const EditDescription& edit, const Analysis& a,
               TargetField& targets) {
  const EditScope scope{edit.which,
                        edit.selection.empty() ? nullptr : &edit.selection};
  const std::string& op = edit.op;
  if (op == "scale") {
    ScaleCurvature(targets, edit.factor, scope);
  } else if (op == "set") {
    SetCurvature(targets, edit.value, scope);
  } else if (op == "negate") {
    NegateCurvature(targets, scope);
  } else if (op == "clamp") {
    ClampCurvature(targets, edit.min, edit.max, scope);
  } else if (op == "enhance") {
    EnhanceFeatures(targets, edit.lambda, scope);
  } else if (op == "cross_scale") {
    const double radius = edit.coarse_scale * a.one_ring;
    if (!(radius > targets.radius))
      throw InvalidInputError(
          "cross_scale: the coarse scale must exceed the targets' scale");
    SetFromField(
        targets,
        ComputeCurvatureField(a.mesh, a.topology,
                              BuildRegions(a.mesh, a.topology, radius), a.rule),
        scope);
  } else if (op == "laplacian") {
    LaplacianSmoothing(targets, a.topology, edit.iterations, scope);
  } else if (op == "bilateral") {
    std::vector<double> magnitudes;
    for (int v = 0; v < targets.size(); ++v)
      if (targets.mask[v] != 0)
        magnitudes.push_back(std::abs(0.5 * (targets.k1[v] + targets.k2[v])));
    BilateralOptions bilateral;
    bilateral.spatial_sigma = edit.spatial_sigma * a.one_ring;
    if (!(edit.range_sigma >= 0) || !std::isfinite(edit.range_sigma))
      throw InvalidInputError(
          "bilateral filter: the range width must be a finite number, not "
          "negative "
          "(0: the median of the mean curvature's magnitude)");
    bilateral.range_sigma =
        edit.range_sigma > 0 ? edit.range_sigma : Percentile(magnitudes, 50);
    bilateral.iterations = edit.iterations;
    BilateralFilter(
        targets, a.mesh,
        BuildRegions(a.mesh, a.topology, 2 * bilateral.spatial_sigma),
        bilateral, scope);
  } else {
    throw InvalidInputError(
        "the edit must be scale, set, negate, clamp, enhance, cross_scale, "
        "bilateral or laplacian, not '" +
        op + "'");
  }
}

}  // namespace cdsp::program
