#ifndef CDSP_RESIDUALS_ORIENTATION_GUARD_H_
#define CDSP_RESIDUALS_ORIENTATION_GUARD_H_

#include <ceres/ceres.h>

#include <array>

namespace cdsp {

/// Keeps a face from folding over: a residual that is always zero but whose
/// evaluation fails when the face (a, b, c) has turned by 90° or more from
/// `reference_normal` or collapsed. Ceres treats a failed evaluation at a
/// trial point as an infeasible step: it rejects the step and shrinks the
/// trust region, so no accepted step flips a face.
///
/// Why it is needed: the conformal term measures unsigned inner angles,
/// which a folded triangle keeps, so E_α alone does not see a fold.
///
/// Parameter blocks: a, b, c (3 doubles each). Jacobians: 1 × 3 zeros.
class OrientationGuard : public ceres::SizedCostFunction<1, 3, 3, 3> {
 public:
  explicit OrientationGuard(const std::array<double, 3>& reference_normal)
      : reference_normal_(reference_normal) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::array<double, 3> reference_normal_;
};

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_ORIENTATION_GUARD_H_
