#ifndef CDSP_RESIDUALS_HINGE_BARRIER_COST_FUNCTION_H_
#define CDSP_RESIDUALS_HINGE_BARRIER_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <memory>

namespace cdsp {

/// Keeps one interior edge away from its fold limit: a smooth barrier on
/// the angle θ between the normals of the edge's two faces,
///
///   r = w ψ(t),   t = (cos θ − cos θ_limit) / (cos θ_onset − cos θ_limit),
///   ψ(t) = (1 − t)² / t for t < 1, else 0,
///
/// so an edge bent less than θ_onset costs nothing and the cost rises
/// smoothly (ψ(1) = ψ'(1) = 0) and without bound as the bend nears
/// θ_limit, where the fold guard (fold_guard.h) refuses the step. The guard
/// alone is a wall: where a scan's spikes hold an edge near its limit, every
/// step the curvature term asks for crosses it and is refused; the barrier
/// lets Levenberg–Marquardt see the limit coming and move elsewhere.
///
/// The faces are (from, to, opposite0) and (to, from, opposite1), the
/// orientation of TopologyEdge. Parameter blocks: from, to, opposite0,
/// opposite1 (3 doubles each). Jacobian: 1 × 3 per block, with θ = |β|,
/// β the signed dihedral angle, and ∂β from DihedralAngleGradient
/// (core/discrete_geometry.h). Returns false
/// for a face of zero area and at or beyond the limit (t ≤ 0).
class HingeBarrierCostFunction
    : public ceres::SizedCostFunction<1, 3, 3, 3, 3> {
 public:
  /// Angles in radians, 0 ≤ onset < limit ≤ π.
  HingeBarrierCostFunction(double onset_angle, double limit_angle,
                           double weight);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// Moves the barrier's angles (the metric evolution's reset).
  void SetRange(double onset_angle, double limit_angle);

 private:
  double cos_limit_, cos_range_, weight_;
};

/// The same residual with Ceres' central-difference Jacobian.
std::unique_ptr<ceres::CostFunction> NumericHingeBarrierCostFunction(
    double onset_angle, double limit_angle, double weight);
/// The numeric twin of `analytic` itself.
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const HingeBarrierCostFunction> analytic);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_HINGE_BARRIER_COST_FUNCTION_H_
