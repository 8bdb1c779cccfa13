#include "residuals/orientation_guard.h"

#include <Eigen/Geometry>

namespace cdsp {

bool OrientationGuard::Evaluate(double const* const* parameters, double* residuals,
                                double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> a(parameters[0]), b(parameters[1]), c(parameters[2]);
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const Eigen::Map<const Eigen::Vector3d> reference(reference_normal_.data());
  if (!(normal.dot(reference) > 0)) return false;
  residuals[0] = 0;
  if (jacobians != nullptr) {
    for (int k = 0; k < 3; ++k)
      if (jacobians[k] != nullptr) jacobians[k][0] = jacobians[k][1] = jacobians[k][2] = 0;
  }
  return true;
}

}  // namespace cdsp
