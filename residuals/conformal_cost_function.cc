#include "residuals/conformal_cost_function.h"

#include <Eigen/Core>

#include "curvature/discrete_geometry.h"
#include "residuals/numeric_twin.h"

namespace cdsp {

bool ConformalCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> corner[3] = {Eigen::Map<const Eigen::Vector3d>(parameters[0]),
                                                       Eigen::Map<const Eigen::Vector3d>(parameters[1]),
                                                       Eigen::Map<const Eigen::Vector3d>(parameters[2])};
  for (int j = 0; j < 3; ++j) {
    // The angle at corner j, with the other two in counter-clockwise order.
    const int b = (j + 1) % 3, c = (j + 2) % 3;
    double angle;
    Eigen::Vector3d gradient[3];
    if (!CornerAngleGradient(corner[j], corner[b], corner[c], &angle, gradient)) return false;
    residuals[j] = weight_ * (reference_angles_[j] - angle);
    if (jacobians == nullptr) continue;
    const int block[3] = {j, b, c};
    for (int k = 0; k < 3; ++k) {
      if (jacobians[block[k]] == nullptr) continue;
      for (int d = 0; d < 3; ++d) jacobians[block[k]][3 * j + d] = -weight_ * gradient[k][d];
    }
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericConformalCostFunction(
    const std::array<double, 3>& reference_angles, double weight) {
  return internal::NumericTwin<3, 3, 3, 3>(
      std::make_shared<ConformalCostFunction>(reference_angles, weight));
}

}  // namespace cdsp
