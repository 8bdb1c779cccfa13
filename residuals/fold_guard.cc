#include "cdsp/residuals/fold_guard.h"

#include <Eigen/Geometry>
#include <cmath>

namespace cdsp {

FoldGuard::FoldGuard(const std::array<int, 3>& apex_blocks,
                     const std::array<double, 3>& limits, int num_blocks,
                     std::shared_ptr<std::atomic<int>> refusals)
    : apex_blocks_(apex_blocks), refusals_(std::move(refusals)) {
  set_num_residuals(1);
  mutable_parameter_block_sizes()->assign(num_blocks, 3);
  for (int j = 0; j < 3; ++j) cos_limits_[j] = std::cos(limits[j]);
}

bool FaceFolds(const double* const corner_positions[3],
               const double* const apex_positions[3],
               const std::array<double, 3>& cos_limits) {
  using Point = Eigen::Map<const Eigen::Vector3d>;
  const Point corner[3] = {Point(corner_positions[0]),
                           Point(corner_positions[1]),
                           Point(corner_positions[2])};
  const Eigen::Vector3d normal =
      (corner[1] - corner[0]).cross(corner[2] - corner[0]);
  int neighbours = 0, against = 0;
  for (int j = 0; j < 3; ++j) {
    if (apex_positions[j] == nullptr) continue;
    // The face across edge (j, j + 1) runs it the other way: (j + 1, j, apex).
    const Eigen::Vector3d from = corner[(j + 1) % 3];
    const Eigen::Vector3d other =
        (corner[j] - from).cross(Point(apex_positions[j]) - from);
    ++neighbours;
    // Written so that a NaN position also counts against.
    against +=
        !(normal.dot(other) >= cos_limits[j] * normal.norm() * other.norm());
  }
  return !(normal.norm() > 0) || 2 * against > neighbours;
}

bool FoldGuard::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const double* apex[3];
  for (int j = 0; j < 3; ++j)
    apex[j] = apex_blocks_[j] < 0 ? nullptr : parameters[apex_blocks_[j]];
  if (FaceFolds(parameters, apex, cos_limits_)) {
    if (refusals_) ++*refusals_;
    return false;
  }
  residuals[0] = 0;
  if (jacobians != nullptr) {
    for (std::size_t k = 0; k < parameter_block_sizes().size(); ++k)
      if (jacobians[k] != nullptr)
        jacobians[k][0] = jacobians[k][1] = jacobians[k][2] = 0;
  }
  return true;
}

MeshFoldGuard::MeshFoldGuard(const std::vector<Face>& faces,
                             const double* positions,
                             std::shared_ptr<std::atomic<int>> refusals)
    : positions_(positions), refusals_(std::move(refusals)) {
  faces_.reserve(faces.size());
  for (const Face& face : faces) {
    PreparedFace prepared{face.corners, face.apex, {}};
    for (int j = 0; j < 3; ++j)
      prepared.cos_limits[j] = std::cos(face.limit[j]);
    faces_.push_back(prepared);
  }
}

void MeshFoldGuard::PrepareForEvaluation(bool /*evaluate_jacobians*/,
                                         bool new_evaluation_point) {
  if (!new_evaluation_point) return;
  folded_ = false;
  for (const PreparedFace& face : faces_) {
    const double* corner[3];
    const double* apex[3];
    for (int j = 0; j < 3; ++j) {
      corner[j] = positions_ + 3 * face.corners[j];
      apex[j] = face.apex[j] < 0 ? nullptr : positions_ + 3 * face.apex[j];
    }
    if (FaceFolds(corner, apex, face.cos_limits)) {
      folded_ = true;
      if (refusals_) ++*refusals_;
      return;
    }
  }
}

FoldVerdict::FoldVerdict(const MeshFoldGuard* guard) : guard_(guard) {}

bool FoldVerdict::Evaluate(double const* const* /*parameters*/,
                           double* residuals, double** jacobians) const {
  if (guard_->folded()) return false;
  residuals[0] = 0;
  if (jacobians != nullptr && jacobians[0] != nullptr)
    jacobians[0][0] = jacobians[0][1] = jacobians[0][2] = 0;
  return true;
}

}  // namespace cdsp
