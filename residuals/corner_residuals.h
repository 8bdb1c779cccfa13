#ifndef CDSP_RESIDUALS_CORNER_RESIDUALS_H_
#define CDSP_RESIDUALS_CORNER_RESIDUALS_H_

#include <Eigen/Core>

#include "cdsp/core/discrete_geometry.h"

namespace cdsp::internal {

/// The shared body of the per-face terms that are a function of each inner
/// angle: r_j = f_j(α_j), j = 0, 1, 2, α_j the angle at corner j of the face
/// (a, b, c). `corner(j, α_j, &r_j, &slope_j)` gives r_j and dr_j/dα_j, or
/// false to refuse the point; the 3 × 3 Jacobian blocks follow by the chain
/// rule with ∂α from Eq. 28–30 (`CornerAngleGradient`). Returns false for a
/// collapsed face or a refused corner.
template <typename Corner>
bool EvaluateCornerResiduals(double const* const* parameters, double* residuals,
                             double** jacobians, const Corner& corner) {
  using Point = Eigen::Map<const Eigen::Vector3d>;
  const Point vertex[3] = {Point(parameters[0]), Point(parameters[1]),
                           Point(parameters[2])};
  for (int j = 0; j < 3; ++j) {
    // The angle at corner j, with the other two in counter-clockwise order.
    const int b = (j + 1) % 3, c = (j + 2) % 3;
    double angle, slope;
    Eigen::Vector3d gradient[3];
    if (!CornerAngleGradient(vertex[j], vertex[b], vertex[c], &angle, gradient))
      return false;
    if (!corner(j, angle, &residuals[j], &slope)) return false;
    if (jacobians == nullptr) continue;
    const int block[3] = {j, b, c};
    for (int k = 0; k < 3; ++k) {
      if (jacobians[block[k]] == nullptr) continue;
      for (int d = 0; d < 3; ++d)
        jacobians[block[k]][3 * j + d] = slope * gradient[k][d];
    }
  }
  return true;
}

}  // namespace cdsp::internal

#endif  // CDSP_RESIDUALS_CORNER_RESIDUALS_H_
