#ifndef CDSP_RESIDUALS_NUMERIC_TWIN_H_
#define CDSP_RESIDUALS_NUMERIC_TWIN_H_

#include <ceres/ceres.h>

#include <memory>

namespace cdsp::internal {

/// Wraps an analytic cost function of fixed size so that Ceres
/// differentiates its residuals (central differences) instead of using its
/// Jacobian: the very same residual code, differentiated numerically.
template <int kResiduals, int... kBlocks>
std::unique_ptr<ceres::CostFunction> NumericTwin(
    std::shared_ptr<const ceres::CostFunction> analytic) {
  struct Residual {
    std::shared_ptr<const ceres::CostFunction> cost;
    bool operator()(const double* a, double* residuals) const {
      const double* parameters[] = {a};
      return cost->Evaluate(parameters, residuals, nullptr);
    }
    bool operator()(const double* a, const double* b, double* residuals) const {
      const double* parameters[] = {a, b};
      return cost->Evaluate(parameters, residuals, nullptr);
    }
    bool operator()(const double* a, const double* b, const double* c,
                    double* residuals) const {
      const double* parameters[] = {a, b, c};
      return cost->Evaluate(parameters, residuals, nullptr);
    }
    bool operator()(const double* a, const double* b, const double* c,
                    const double* d, double* residuals) const {
      const double* parameters[] = {a, b, c, d};
      return cost->Evaluate(parameters, residuals, nullptr);
    }
  };
  return std::make_unique<ceres::NumericDiffCostFunction<
      Residual, ceres::CENTRAL, kResiduals, kBlocks...>>(
      new Residual{std::move(analytic)});
}

}  // namespace cdsp::internal

#endif  // CDSP_RESIDUALS_NUMERIC_TWIN_H_
