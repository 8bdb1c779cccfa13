#ifndef CDSP_RESIDUALS_FOLD_GUARD_H_
#define CDSP_RESIDUALS_FOLD_GUARD_H_

#include <ceres/ceres.h>

#include <atomic>
#include <memory>

namespace cdsp {

/// Keeps the two faces of an interior edge from folding onto each other: a
/// residual that is always zero but whose evaluation fails when the angle
/// between the faces' normals exceeds a limit, or a face collapses. Ceres
/// treats a failed evaluation at a trial point as an infeasible step: it
/// rejects the step and shrinks the trust region, so no accepted step folds
/// a face over its neighbour. Each failure adds one to `refusals` when
/// given (shared by many guards: the solver's report counts the steps they
/// refused).
///
/// Why it is needed: the conformal term measures unsigned inner angles,
/// which a folded triangle keeps, so E_α alone does not see a fold. Why
/// against the neighbour and not the face's own former orientation: a large
/// smooth deformation may turn every face far from where it was without
/// folding any.
///
/// The edge runs from → to in face 0 = (from, to, opposite0) and to → from
/// in face 1 = (to, from, opposite1). Parameter blocks: from, to,
/// opposite0, opposite1 (3 doubles each). Jacobians: 1 × 3 zeros.
class FoldGuard : public ceres::SizedCostFunction<1, 3, 3, 3, 3> {
 public:
  /// Refuses when the normals' angle exceeds `limit` (radians, in (0, π)).
  FoldGuard(double limit, std::shared_ptr<std::atomic<int>> refusals = nullptr);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double cos_limit_;
  std::shared_ptr<std::atomic<int>> refusals_;
};

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_FOLD_GUARD_H_
