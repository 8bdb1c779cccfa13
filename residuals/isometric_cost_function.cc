#include "cdsp/residuals/isometric_cost_function.h"

#include <Eigen/Core>

#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {

bool IsometricCostFunction::Evaluate(double const* const* parameters,
                                     double* residuals,
                                     double** jacobians) const {
  const Eigen::Vector3d e = Eigen::Map<const Eigen::Vector3d>(parameters[1]) -
                            Eigen::Map<const Eigen::Vector3d>(parameters[0]);
  const double length = e.norm();
  if (!(length > 0) || !(reference_length_ > 0)) return false;
  residuals[0] = weight_ * (1 - length / reference_length_);
  if (jacobians == nullptr) return true;
  const Eigen::Vector3d d_b = -weight_ / (reference_length_ * length) * e;
  for (int c = 0; c < 3; ++c) {
    if (jacobians[0] != nullptr) jacobians[0][c] = -d_b[c];
    if (jacobians[1] != nullptr) jacobians[1][c] = d_b[c];
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericIsometricCostFunction(
    double reference_length, double weight) {
  return NumericTwinOf(
      std::make_shared<IsometricCostFunction>(reference_length, weight));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const IsometricCostFunction> analytic) {
  return internal::NumericTwin<1, 3, 3>(std::move(analytic));
}

}  // namespace cdsp
