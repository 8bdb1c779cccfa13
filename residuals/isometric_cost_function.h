#ifndef CDSP_RESIDUALS_ISOMETRIC_COST_FUNCTION_H_
#define CDSP_RESIDUALS_ISOMETRIC_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <memory>

namespace cdsp {

/// The isometric (edge length) term of one edge (paper Eq. 6):
///
///   r = w (1 − |e'| / |e_ref|),   e' = b − a,   w = sqrt(k_m A_e).
///
/// Parameter blocks: a, b (3 doubles each). Jacobians: 1 × 3 per block,
/// ∂r/∂b = −w ē' / |e_ref| and ∂r/∂a = +w ē' / |e_ref| (Eq. 27). Returns
/// false when the edge has zero length (ē' undefined). `reference_length`
/// must be positive.
class IsometricCostFunction : public ceres::SizedCostFunction<1, 3, 3> {
 public:
  IsometricCostFunction(double reference_length, double weight)
      : reference_length_(reference_length), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// Moves the term to another reference (the metric evolution's reset).
  void SetReference(double reference_length, double weight) {
    reference_length_ = reference_length;
    weight_ = weight;
  }

 private:
  double reference_length_;
  double weight_;
};

/// The same residual with Ceres' central-difference Jacobian.
std::unique_ptr<ceres::CostFunction> NumericIsometricCostFunction(
    double reference_length, double weight);
/// The numeric twin of `analytic` itself: it follows its SetReference.
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const IsometricCostFunction> analytic);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_ISOMETRIC_COST_FUNCTION_H_
