#ifndef CDSP_RESIDUALS_FOLD_GUARD_H_
#define CDSP_RESIDUALS_FOLD_GUARD_H_

#include <ceres/ceres.h>

#include <array>
#include <atomic>
#include <memory>
#include <vector>

namespace cdsp {

/// Keeps a face from folding over its neighbours: a residual that is always
/// zero but whose evaluation fails when the face (a, b, c) has collapsed, or
/// when its normal is further than its edge's limit from the normals of more
/// than half of its edge neighbours. Ceres treats a failed evaluation at a
/// trial point as an infeasible step: it rejects the step and shrinks the
/// trust region, so no accepted step folds a face over. Each failure adds
/// one to `refusals` when given (shared by many guards: the solver's report
/// counts the steps they refused).
///
/// Why it is needed: the conformal term measures unsigned inner angles,
/// which a folded triangle keeps, so E_α alone does not see a fold. Why
/// against the neighbours and not the face's former orientation: a large
/// smooth deformation may turn every face far from where it was without
/// folding any. Why a majority: a single sharp edge is a crease the targets
/// may ask for; a face turned over has all its neighbours against it (two
/// of three when two faces fold together).
///
/// Parameter blocks: a, b, c, then the apexes of the neighbours (the vertex
/// opposite edge (a, b), (b, c), (c, a) in the face across it), each vertex
/// once: on a vertex of valence 3 two neighbours share their apex (3 doubles
/// each). Jacobians: zeros.
class FoldGuard : public ceres::CostFunction {
 public:
  /// `apex_blocks[j]`: the parameter block of the apex across edge j (from
  /// corner j to corner j + 1), −1 on the boundary; `limits[j]` the largest
  /// angle (radians) allowed between the normals of this face and that one;
  /// `num_blocks` the parameter blocks in all.
  FoldGuard(const std::array<int, 3>& apex_blocks, const std::array<double, 3>& limits, int num_blocks,
            std::shared_ptr<std::atomic<int>> refusals = nullptr);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::array<int, 3> apex_blocks_;
  std::array<double, 3> cos_limits_;
  std::shared_ptr<std::atomic<int>> refusals_;
};

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_FOLD_GUARD_H_
