#include "cdsp/curvature/score.h"

#include <cmath>
#include <string>

#include "cdsp/core/errors.h"

namespace cdsp {

Score ComputeScore(const MultiScaleTargets& targets,
                   const std::vector<CurvatureField>& original,
                   const std::vector<CurvatureField>& achieved,
                   const std::vector<double>& vertex_areas) {
  if (original.size() != targets.size() || achieved.size() != targets.size()) {
    throw InvalidInputError(
        "score: need one original and one achieved field per target scale");
  }
  Score score;
  for (std::size_t s = 0; s < targets.size(); ++s) {
    const TargetField& t = targets[s];
    const int n = t.size();
    if (original[s].size() != n || achieved[s].size() != n ||
        static_cast<int>(vertex_areas.size()) != n) {
      throw InvalidInputError("score: fields of different sizes at scale " +
                              std::to_string(s));
    }
    if (original[s].radius != t.radius || achieved[s].radius != t.radius) {
      throw InvalidInputError("score: the fields at scale " +
                              std::to_string(s) +
                              " are not at the targets' radius");
    }
    ScaleScore scale;
    scale.radius = t.radius;
    for (int v = 0; v < n; ++v) {
      auto add = [&](double target, double before, double after) {
        scale.achieved_error +=
            vertex_areas[v] * (target - after) * (target - after);
        scale.initial_error +=
            vertex_areas[v] * (target - before) * (target - before);
      };
      if (t.mask[v] & kTargetK1)
        add(t.k1[v], original[s].k1[v], achieved[s].k1[v]);
      if (t.mask[v] & kTargetK2)
        add(t.k2[v], original[s].k2[v], achieved[s].k2[v]);
    }
    score.overall.achieved_error += scale.achieved_error;
    score.overall.initial_error += scale.initial_error;
    score.per_scale.push_back(scale);
  }
  return score;
}

std::vector<double> TargetErrors(const TargetField& targets,
                                 const CurvatureField& achieved) {
  if (achieved.size() != targets.size())
    throw InvalidInputError("target errors: " + std::to_string(targets.size()) +
                            " targets for " + std::to_string(achieved.size()) +
                            " vertices");
  std::vector<double> errors(targets.size(), 0.0);
  for (int v = 0; v < targets.size(); ++v) {
    double squared = 0;
    if (targets.mask[v] & kTargetK1)
      squared += std::pow(targets.k1[v] - achieved.k1[v], 2);
    if (targets.mask[v] & kTargetK2)
      squared += std::pow(targets.k2[v] - achieved.k2[v], 2);
    errors[v] = std::sqrt(squared);
  }
  return errors;
}

}  // namespace cdsp
