#ifndef CDSP_RESIDUALS_ANGLE_BARRIER_COST_FUNCTION_H_
#define CDSP_RESIDUALS_ANGLE_BARRIER_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <array>
#include <memory>

namespace cdsp {

/// Keeps one face (a, b, c) away from degeneracy: a smooth barrier on the
/// sines of its inner angles,
///
///   r_j = w ψ(sin α'_j / sin θ_j),   ψ(t) = (1 − t)² / t for t < 1, else 0,
///
/// j = 0, 1, 2, with θ_j the corner's floor angle. A corner whose angle
/// stays within [θ_j, 180° − θ_j] costs nothing; below it the cost rises
/// smoothly (ψ(1) = ψ'(1) = 0) and without bound as the angle nears 0° or
/// 180° (a sliver or a cap), so Levenberg–Marquardt sees a face degenerating
/// before it collapses, where a wall would only refuse the step.
///
/// Why a barrier and not only the metric term: the metric term keeps each
/// outer iteration's reference angles, and the metric evolution resets them,
/// so over several solves a face's angles can drift to 0°; the floors stay
/// those of the input.
///
/// Below a second, smaller angle per corner, the wall, the evaluation
/// fails: Ceres rejects a trial step that jumps past the barrier into a
/// sliver (a long step can: the barrier's cost is finite above 0°).
///
/// Parameter blocks: a, b, c (3 doubles each). Jacobians: 3 × 3 row-major
/// per block, ∂r_j/∂x = w ψ'(t) cos α'_j / sin θ_j ∂α'_j/∂x with ∂α from
/// Eq. 28–30 (`CornerAngleGradient`). Returns false for a face of zero area
/// and for a corner within its wall of 0° or 180°.
class AngleBarrierCostFunction : public ceres::SizedCostFunction<3, 3, 3, 3> {
 public:
  /// `floor_angles` and `wall_angles` in radians, each floor in (0, π/2)
  /// and each wall in [0, floor).
  AngleBarrierCostFunction(const std::array<double, 3>& floor_angles,
                           double weight,
                           const std::array<double, 3>& wall_angles = {0, 0,
                                                                       0});
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::array<double, 3> floor_sines_, wall_sines_;
  double weight_;
};

/// The same residual with Ceres' central-difference Jacobian.
std::unique_ptr<ceres::CostFunction> NumericAngleBarrierCostFunction(
    const std::array<double, 3>& floor_angles, double weight,
    const std::array<double, 3>& wall_angles = {0, 0, 0});
/// The numeric twin of `analytic` itself.
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const AngleBarrierCostFunction> analytic);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_ANGLE_BARRIER_COST_FUNCTION_H_
