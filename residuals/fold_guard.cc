#include "residuals/fold_guard.h"

#include <Eigen/Geometry>
#include <cmath>

namespace cdsp {

FoldGuard::FoldGuard(const std::array<int, 3>& apex_blocks, const std::array<double, 3>& limits, int num_blocks,
                     std::shared_ptr<std::atomic<int>> refusals)
    : apex_blocks_(apex_blocks), refusals_(std::move(refusals)) {
  set_num_residuals(1);
  mutable_parameter_block_sizes()->assign(num_blocks, 3);
  for (int j = 0; j < 3; ++j) cos_limits_[j] = std::cos(limits[j]);
}

bool FoldGuard::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  using Point = Eigen::Map<const Eigen::Vector3d>;
  const Point corner[3] = {Point(parameters[0]), Point(parameters[1]), Point(parameters[2])};
  const Eigen::Vector3d normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
  int neighbours = 0, against = 0;
  for (int j = 0; j < 3; ++j) {
    if (apex_blocks_[j] < 0) continue;
    // The face across edge (j, j + 1) runs it the other way: (j + 1, j, apex).
    const Eigen::Vector3d& from = corner[(j + 1) % 3];
    const Eigen::Vector3d other = (corner[j] - from).cross(Point(parameters[apex_blocks_[j]]) - from);
    ++neighbours;
    // Written so that a NaN position also counts against.
    against += !(normal.dot(other) >= cos_limits_[j] * normal.norm() * other.norm());
  }
  if (!(normal.norm() > 0) || 2 * against > neighbours) {
    if (refusals_) ++*refusals_;
    return false;
  }
  residuals[0] = 0;
  if (jacobians != nullptr) {
    for (std::size_t k = 0; k < parameter_block_sizes().size(); ++k)
      if (jacobians[k] != nullptr) jacobians[k][0] = jacobians[k][1] = jacobians[k][2] = 0;
  }
  return true;
}

}  // namespace cdsp
