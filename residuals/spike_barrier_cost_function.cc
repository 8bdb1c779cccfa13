#include "cdsp/residuals/spike_barrier_cost_function.h"

#include <Eigen/Core>
#include <cmath>
#include <utility>

#include "cdsp/residuals/barrier.h"

namespace cdsp {
namespace {

using Eigen::Vector3d;

Vector3d EdgeVector(double const* const* parameters,
                    const SpikeBarrierCostFunction::Edge& e) {
  return Eigen::Map<const Vector3d>(parameters[e.b]) -
         Eigen::Map<const Vector3d>(parameters[e.a]);
}

// The residual alone, for Ceres' numeric differentiation.
struct SpikeResidual {
  std::shared_ptr<const SpikeBarrierCostFunction> cost;
  bool operator()(double const* const* parameters, double* residuals) const {
    return cost->Evaluate(parameters, residuals, nullptr);
  }
};

}  // namespace

SpikeBarrierCostFunction::SpikeBarrierCostFunction(int num_blocks,
                                                   std::vector<Edge> edges,
                                                   double onset, double limit,
                                                   double weight)
    : edges_(std::move(edges)),
      log_limit_(std::log(limit)),
      log_range_(std::log(limit) - std::log(onset)),
      weight_(weight) {
  set_num_residuals(1);
  mutable_parameter_block_sizes()->assign(num_blocks, 3);
}

double SpikeBarrierCostFunction::Excess(double const* const* parameters) const {
  double x = 0;
  for (const Edge& e : edges_) {
    const double l2 = EdgeVector(parameters, e).squaredNorm();
    if (!(l2 > 0)) return std::nan("");
    x += e.coefficient * (0.5 * std::log(l2) - std::log(e.length));
  }
  return x;
}

bool SpikeBarrierCostFunction::Evaluate(double const* const* parameters,
                                        double* residuals,
                                        double** jacobians) const {
  const double x = Excess(parameters);
  if (std::isnan(x)) return false;
  const double t = (log_limit_ - x) / log_range_;
  if (!(t > 0)) return false;
  residuals[0] = internal::BarrierValue(weight_, t);
  if (jacobians == nullptr) return true;
  const int blocks = static_cast<int>(parameter_block_sizes().size());
  for (int k = 0; k < blocks; ++k)
    if (jacobians[k] != nullptr)
      jacobians[k][0] = jacobians[k][1] = jacobians[k][2] = 0;
  const double scale = -internal::BarrierSlope(weight_, t) / log_range_;
  if (scale == 0) return true;
  for (const Edge& e : edges_) {
    const Vector3d d = EdgeVector(parameters, e);
    const Vector3d grad = (scale * e.coefficient / d.squaredNorm()) * d;
    for (int i = 0; i < 3; ++i) {
      if (jacobians[e.b] != nullptr) jacobians[e.b][i] += grad[i];
      if (jacobians[e.a] != nullptr) jacobians[e.a][i] -= grad[i];
    }
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const SpikeBarrierCostFunction> analytic) {
  auto numeric = std::make_unique<
      ceres::DynamicNumericDiffCostFunction<SpikeResidual, ceres::CENTRAL>>(
      new SpikeResidual{analytic});
  for (std::size_t k = 0; k < analytic->parameter_block_sizes().size(); ++k)
    numeric->AddParameterBlock(3);
  numeric->SetNumResiduals(1);
  return numeric;
}

}  // namespace cdsp
