#ifndef CDSP_RESIDUALS_FOLD_GUARD_H_
#define CDSP_RESIDUALS_FOLD_GUARD_H_

#include <ceres/ceres.h>

#include <Eigen/Core>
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
  FoldGuard(const std::array<int, 3>& apex_blocks,
            const std::array<double, 3>& limits, int num_blocks,
            std::shared_ptr<std::atomic<int>> refusals = nullptr);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::array<int, 3> apex_blocks_;
  std::array<double, 3> cos_limits_;
  std::shared_ptr<std::atomic<int>> refusals_;
};

/// FoldGuard's test: true when the face with corners `corner` (x, y, z
/// each) has collapsed, or its normal is further than `cos_limits[j]`
/// (cosines) from the normal of the face across edge j (corner j to j + 1,
/// apex `apex[j]`, null on the boundary) for more than half of its
/// neighbours. A NaN counts as a fold.
bool FaceFolds(const double* const corner[3], const double* const apex[3],
               const std::array<double, 3>& cos_limits);

/// The FoldGuard of every face of a mesh at once, as a problem's evaluation
/// callback (ceres::Problem::Options::evaluation_callback): before each
/// evaluation at a new point it tests every face on the positions Ceres is
/// about to evaluate, and a FoldVerdict residual turns a fold into a failed
/// evaluation. Same steps refused as one FoldGuard per face, for one row of
/// the Jacobian instead of one per face (and no zero blocks in JᵀJ).
class MeshFoldGuard : public ceres::EvaluationCallback {
 public:
  struct Face {
    std::array<int, 3> corners;           ///< vertex indices
    std::array<int, 3> apex{-1, -1, -1};  ///< across edge j, −1 on the boundary
    std::array<double, 3> limit{};        ///< radians, as FoldGuard's limits
  };
  /// `positions`: the problem's parameter buffer (3 doubles per vertex),
  /// which must outlive the guard. Each new point with a fold adds one to
  /// `refusals` when given, whichever residual fails first.
  MeshFoldGuard(const std::vector<Face>& faces, const double* positions,
                std::shared_ptr<std::atomic<int>> refusals = nullptr);
  void PrepareForEvaluation(bool evaluate_jacobians,
                            bool new_evaluation_point) override;
  /// Whether a face folded at the point last prepared.
  bool folded() const { return folded_; }

 private:
  struct PreparedFace {
    std::array<int, 3> corners, apex;
    std::array<double, 3> cos_limits;
  };
  std::vector<PreparedFace> faces_;
  const double* positions_;
  std::shared_ptr<std::atomic<int>> refusals_;
  bool folded_ = false;
};

/// The verdict of a MeshFoldGuard as a residual: always zero, over one
/// parameter block (3 doubles, any vertex's; it must not be constant, or
/// Ceres would never evaluate it), and failing where the guard found a
/// fold. Added as the problem's first residual block, it ends the
/// evaluation of a folded trial point before the other terms are computed.
class FoldVerdict : public ceres::SizedCostFunction<1, 3> {
 public:
  explicit FoldVerdict(const MeshFoldGuard* guard);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const MeshFoldGuard* guard_;
};

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_FOLD_GUARD_H_
