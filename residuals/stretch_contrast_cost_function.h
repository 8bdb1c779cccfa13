#ifndef CDSP_RESIDUALS_STRETCH_CONTRAST_COST_FUNCTION_H_
#define CDSP_RESIDUALS_STRETCH_CONTRAST_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <array>
#include <memory>

namespace cdsp {

/// Keeps an edge's stretch against the input in line with its faces'
/// other edges (not the paper's): with s_pq = log(|q − p| / L_pq), L the
/// input's length,
///
///   r = w (s_ab − (1 / 2K) Σ_c (s_ac + s_bc)),
///
/// over the K apexes c of the edge (a, b)'s faces (K = 2 inside, 1 on the
/// boundary). A smooth deformation stretches neighbouring edges alike,
/// however much (r stays near 0 under a rescaling, a bend or a blob blown
/// up to a sphere); a vertex flung out stretches its own edges alone. The
/// metric term cannot see that, for its reference moves on with the
/// shape in every outer iteration; this term keeps the input's lengths.
///
/// Parameter blocks: a, b, then the K apexes (3 doubles each). Jacobian:
/// 1 × 3 per block, from ∂s_pq/∂q = (q − p) / |q − p|² = −∂s_pq/∂p:
///   ∂r/∂a = w ((a − b) / l_ab² + (1 / 2K) Σ_c (c − a) / l_ac²),
///   ∂r/∂b = w ((b − a) / l_ab² + (1 / 2K) Σ_c (c − b) / l_bc²),
///   ∂r/∂c = −(w / 2K) ((c − a) / l_ac² + (c − b) / l_bc²).
/// Returns false when an edge has zero length.
template <int kApexes>
class StretchContrastCostFunction;

template <>
class StretchContrastCostFunction<2>
    : public ceres::SizedCostFunction<1, 3, 3, 3, 3> {
 public:
  /// `lengths`: the input's |ab|, then |ac|, |bc| per apex c; all positive.
  StretchContrastCostFunction(const std::array<double, 5>& lengths,
                              double weight)
      : lengths_(lengths), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::array<double, 5> lengths_;
  double weight_;
};

template <>
class StretchContrastCostFunction<1>
    : public ceres::SizedCostFunction<1, 3, 3, 3> {
 public:
  StretchContrastCostFunction(const std::array<double, 3>& lengths,
                              double weight)
      : lengths_(lengths), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::array<double, 3> lengths_;
  double weight_;
};

/// The numeric twins (central differences of the same residual).
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const StretchContrastCostFunction<2>> analytic);
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const StretchContrastCostFunction<1>> analytic);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_STRETCH_CONTRAST_COST_FUNCTION_H_
