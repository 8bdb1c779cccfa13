#include "cdsp/residuals/angle_barrier_cost_function.h"

#include <cmath>

#include "cdsp/residuals/barrier.h"
#include "cdsp/residuals/corner_residuals.h"
#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {

AngleBarrierCostFunction::AngleBarrierCostFunction(
    const std::array<double, 3>& floor_angles, double weight,
    const std::array<double, 3>& wall_angles)
    : weight_(weight) {
  for (int j = 0; j < 3; ++j) {
    floor_sines_[j] = std::sin(floor_angles[j]);
    wall_sines_[j] = std::sin(wall_angles[j]);
  }
}

bool AngleBarrierCostFunction::Evaluate(double const* const* parameters,
                                        double* residuals,
                                        double** jacobians) const {
  return internal::EvaluateCornerResiduals(
      parameters, residuals, jacobians,
      [this](int j, double angle, double* residual, double* slope) {
        if (!(std::sin(angle) > wall_sines_[j])) return false;
        const double t = std::sin(angle) / floor_sines_[j];
        *residual = internal::BarrierValue(weight_, t);
        // dr/dα = w ψ'(t) dt/dα, dt/dα = cos α / sin θ.
        *slope = internal::BarrierSlope(weight_, t) * std::cos(angle) /
                 floor_sines_[j];
        return true;
      });
}

std::unique_ptr<ceres::CostFunction> NumericAngleBarrierCostFunction(
    const std::array<double, 3>& floor_angles, double weight,
    const std::array<double, 3>& wall_angles) {
  return NumericTwinOf(std::make_shared<AngleBarrierCostFunction>(
      floor_angles, weight, wall_angles));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const AngleBarrierCostFunction> analytic) {
  return internal::NumericTwin<3, 3, 3, 3>(std::move(analytic));
}

}  // namespace cdsp
