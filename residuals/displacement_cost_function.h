#ifndef CDSP_RESIDUALS_DISPLACEMENT_COST_FUNCTION_H_
#define CDSP_RESIDUALS_DISPLACEMENT_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <array>
#include <memory>

namespace cdsp {

/// The displacement term of one vertex (paper Eq. 8):
///
///   r = w (v' − v_ref),   w = sqrt(k_d).
///
/// Parameter block: v' (3 doubles). Jacobian: 3 × 3, w I.
class DisplacementCostFunction : public ceres::SizedCostFunction<3, 3> {
 public:
  DisplacementCostFunction(const std::array<double, 3>& reference,
                           double weight)
      : reference_(reference), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// Moves the term to another reference (the metric evolution's reset).
  void SetReference(const std::array<double, 3>& reference) {
    reference_ = reference;
  }

 private:
  std::array<double, 3> reference_;
  double weight_;
};

/// The same residual with Ceres' central-difference Jacobian.
std::unique_ptr<ceres::CostFunction> NumericDisplacementCostFunction(
    const std::array<double, 3>& reference, double weight);
/// The numeric twin of `analytic` itself: it follows its SetReference.
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const DisplacementCostFunction> analytic);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_DISPLACEMENT_COST_FUNCTION_H_
