#ifndef CDSP_CURVATURE_SCORE_H_
#define CDSP_CURVATURE_SCORE_H_

#include <vector>

#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"

namespace cdsp {

/// How well targets were met at one scale, or overall (paper Eq. 16):
///   σ = 1 − Σ_i A_i [(κ̂1 − κ'1)² + (κ̂2 − κ'2)²] / Σ_i A_i [(κ̂1 − κ1)² + (κ̂2 −
///   κ2)²],
/// κ the original curvatures, κ' the achieved ones, A_i the smallest-scale
/// barycentric areas of the original mesh, the sums over set targets only.
/// 1 means every target met; 0 no better than the original.
struct ScaleScore {
  double radius = 0;
  double achieved_error = 0;  ///< the numerator
  double initial_error = 0;   ///< the denominator
  /// False when the targets equal the original curvatures (σ is 0/0).
  bool defined() const { return initial_error > 0; }
  /// σ; 1 when undefined with nothing left to achieve, 0 otherwise.
  double sigma() const {
    if (defined()) return 1 - achieved_error / initial_error;
    return achieved_error == 0 ? 1 : 0;
  }
};

struct Score {
  std::vector<ScaleScore> per_scale;  ///< in the order of the targets
  ScaleScore overall;                 ///< sums over all scales
};

/// σ per scale and overall. `original[s]` and `achieved[s]` are the fields
/// at the scale of `targets[s]`; `vertex_areas` the original mesh's
/// smallest-scale areas (CurvatureField::area at radius 0). Throws
/// InvalidInputError when sizes or scales do not match.
Score ComputeScore(const MultiScaleTargets& targets,
                   const std::vector<CurvatureField>& original,
                   const std::vector<CurvatureField>& achieved,
                   const std::vector<double>& vertex_areas);

/// Each vertex's distance from its targets, the term σ sums (without the
/// area): sqrt((κ̂1 − κ'1)² + (κ̂2 − κ'2)²) over the curvatures it has
/// targets for, 0 where it has none. `achieved` is at the targets' scale.
/// Throws InvalidInputError when the sizes differ.
std::vector<double> TargetErrors(const TargetField& targets,
                                 const CurvatureField& achieved);

}  // namespace cdsp

#endif  // CDSP_CURVATURE_SCORE_H_
