#include "cdsp/residuals/hinge_barrier_cost_function.h"

#include <cmath>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/residuals/barrier.h"
#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {

HingeBarrierCostFunction::HingeBarrierCostFunction(double onset_angle,
                                                   double limit_angle,
                                                   double weight)
    : weight_(weight) {
  SetRange(onset_angle, limit_angle);
}

void HingeBarrierCostFunction::SetRange(double onset_angle,
                                        double limit_angle) {
  cos_limit_ = std::cos(limit_angle);
  cos_range_ = std::cos(onset_angle) - std::cos(limit_angle);
}

// θ = |β|, β the hinge's signed dihedral angle, so cos θ = cos β.
bool HingeBarrierCostFunction::Evaluate(double const* const* parameters,
                                        double* residuals,
                                        double** jacobians) const {
  using Point = Eigen::Map<const Eigen::Vector3d>;
  const Hinge hinge{Point(parameters[0]), Point(parameters[1]),
                    Point(parameters[2]), Point(parameters[3])};
  double beta;
  Eigen::Vector3d gradient[4];
  if (!DihedralAngleGradient(hinge, &beta, gradient)) return false;
  const double t = (std::cos(beta) - cos_limit_) / cos_range_;
  if (!(t > 0)) return false;
  residuals[0] = internal::BarrierValue(weight_, t);
  if (jacobians == nullptr) return true;
  // dr/dβ = w ψ'(t) (−sin β) / (cos θ_onset − cos θ_limit).
  const double slope =
      -internal::BarrierSlope(weight_, t) * std::sin(beta) / cos_range_;
  for (int block = 0; block < 4; ++block) {
    if (jacobians[block] == nullptr) continue;
    Eigen::Map<Eigen::Vector3d> jacobian(jacobians[block]);
    jacobian = slope * gradient[block];
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericHingeBarrierCostFunction(
    double onset_angle, double limit_angle, double weight) {
  return NumericTwinOf(std::make_shared<HingeBarrierCostFunction>(
      onset_angle, limit_angle, weight));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const HingeBarrierCostFunction> analytic) {
  return internal::NumericTwin<1, 3, 3, 3, 3>(std::move(analytic));
}

}  // namespace cdsp
