#include "cdsp/residuals/conformal_cost_function.h"

#include "cdsp/residuals/corner_residuals.h"
#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {

bool ConformalCostFunction::Evaluate(double const* const* parameters,
                                     double* residuals,
                                     double** jacobians) const {
  return internal::EvaluateCornerResiduals(
      parameters, residuals, jacobians,
      [this](int j, double angle, double* residual, double* slope) {
        *residual = weight_ * (reference_angles_[j] - angle);
        *slope = -weight_;
        return true;
      });
}

std::unique_ptr<ceres::CostFunction> NumericConformalCostFunction(
    const std::array<double, 3>& reference_angles, double weight) {
  return NumericTwinOf(
      std::make_shared<ConformalCostFunction>(reference_angles, weight));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const ConformalCostFunction> analytic) {
  return internal::NumericTwin<3, 3, 3, 3>(std::move(analytic));
}

}  // namespace cdsp
