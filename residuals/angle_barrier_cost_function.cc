#include "residuals/angle_barrier_cost_function.h"

#include <Eigen/Core>
#include <cmath>

#include "curvature/discrete_geometry.h"
#include "residuals/numeric_twin.h"

namespace cdsp {

AngleBarrierCostFunction::AngleBarrierCostFunction(const std::array<double, 3>& floor_angles, double weight,
                                                   const std::array<double, 3>& wall_angles)
    : weight_(weight) {
  for (int j = 0; j < 3; ++j) {
    floor_sines_[j] = std::sin(floor_angles[j]);
    wall_sines_[j] = std::sin(wall_angles[j]);
  }
}

bool AngleBarrierCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                        double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> corner[3] = {Eigen::Map<const Eigen::Vector3d>(parameters[0]),
                                                       Eigen::Map<const Eigen::Vector3d>(parameters[1]),
                                                       Eigen::Map<const Eigen::Vector3d>(parameters[2])};
  for (int j = 0; j < 3; ++j) {
    const int b = (j + 1) % 3, c = (j + 2) % 3;
    double angle;
    Eigen::Vector3d gradient[3];
    if (!CornerAngleGradient(corner[j], corner[b], corner[c], &angle, gradient)) return false;
    if (!(std::sin(angle) > wall_sines_[j])) return false;
    const double t = std::sin(angle) / floor_sines_[j];
    residuals[j] = t < 1 ? weight_ * (1 - t) * (1 - t) / t : 0;
    if (jacobians == nullptr) continue;
    // dr/dα = w ψ'(t) dt/dα, ψ'(t) = (t² − 1) / t², dt/dα = cos α / sin θ.
    const double slope = t < 1 ? weight_ * (t * t - 1) / (t * t) * std::cos(angle) / floor_sines_[j] : 0;
    const int block[3] = {j, b, c};
    for (int k = 0; k < 3; ++k) {
      if (jacobians[block[k]] == nullptr) continue;
      for (int d = 0; d < 3; ++d) jacobians[block[k]][3 * j + d] = slope * gradient[k][d];
    }
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericAngleBarrierCostFunction(const std::array<double, 3>& floor_angles,
                                                                      double weight,
                                                                      const std::array<double, 3>& wall_angles) {
  return internal::NumericTwin<3, 3, 3, 3>(
      std::make_shared<AngleBarrierCostFunction>(floor_angles, weight, wall_angles));
}

}  // namespace cdsp
