#include "cdsp/residuals/displacement_cost_function.h"

#include <cmath>

#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {

bool DisplacementCostFunction::Evaluate(double const* const* parameters,
                                        double* residuals,
                                        double** jacobians) const {
  for (int c = 0; c < 3; ++c) {
    residuals[c] = weight_ * (parameters[0][c] - reference_[c]);
    if (!std::isfinite(residuals[c])) return false;
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        jacobians[0][3 * r + c] = r == c ? weight_ : 0;
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericDisplacementCostFunction(
    const std::array<double, 3>& reference, double weight) {
  return NumericTwinOf(
      std::make_shared<DisplacementCostFunction>(reference, weight));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const DisplacementCostFunction> analytic) {
  return internal::NumericTwin<3, 3>(std::move(analytic));
}

}  // namespace cdsp
