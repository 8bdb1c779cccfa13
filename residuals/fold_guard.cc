#include "residuals/fold_guard.h"

#include <Eigen/Geometry>
#include <cmath>

namespace cdsp {

FoldGuard::FoldGuard(double limit, std::shared_ptr<std::atomic<int>> refusals)
    : cos_limit_(std::cos(limit)), refusals_(std::move(refusals)) {}

bool FoldGuard::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> from(parameters[0]), to(parameters[1]), opposite0(parameters[2]),
      opposite1(parameters[3]);
  const Eigen::Vector3d n0 = (to - from).cross(opposite0 - from);
  const Eigen::Vector3d n1 = (from - to).cross(opposite1 - to);
  const double scale = n0.norm() * n1.norm();
  // Written so that a NaN position or a collapsed face also refuses.
  if (!(scale > 0 && n0.dot(n1) >= cos_limit_ * scale)) {
    if (refusals_) ++*refusals_;
    return false;
  }
  residuals[0] = 0;
  if (jacobians != nullptr) {
    for (int k = 0; k < 4; ++k)
      if (jacobians[k] != nullptr) jacobians[k][0] = jacobians[k][1] = jacobians[k][2] = 0;
  }
  return true;
}

}  // namespace cdsp
