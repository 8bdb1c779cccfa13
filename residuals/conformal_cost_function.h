#ifndef CDSP_RESIDUALS_CONFORMAL_COST_FUNCTION_H_
#define CDSP_RESIDUALS_CONFORMAL_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <array>
#include <memory>

namespace cdsp {

/// The conformal (face angle) term of one face (paper Eq. 7):
///
///   r_j = w (α_ref,j − α'_j),  j = 0, 1, 2,   w = sqrt(k_α A_f),
///
/// α'_j the inner angle at corner j of the face (a, b, c) in its current
/// position, α_ref its reference angles.
///
/// Parameter blocks: a, b, c (3 doubles each). Jacobians: 3 × 3 row-major
/// per block, ∂r_j/∂x = −w ∂α'_j/∂x from Eq. 28–30 (`CornerAngleGradient`).
/// Returns false for a face of zero area.
class ConformalCostFunction : public ceres::SizedCostFunction<3, 3, 3, 3> {
 public:
  ConformalCostFunction(const std::array<double, 3>& reference_angles,
                        double weight)
      : reference_angles_(reference_angles), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// Moves the term to another reference (the metric evolution's reset).
  void SetReference(const std::array<double, 3>& reference_angles,
                    double weight) {
    reference_angles_ = reference_angles;
    weight_ = weight;
  }

 private:
  std::array<double, 3> reference_angles_;
  double weight_;
};

/// The same residual with Ceres' central-difference Jacobian.
std::unique_ptr<ceres::CostFunction> NumericConformalCostFunction(
    const std::array<double, 3>& reference_angles, double weight);
/// The numeric twin of `analytic` itself: it follows its SetReference.
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const ConformalCostFunction> analytic);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_CONFORMAL_COST_FUNCTION_H_
