#include "cdsp/residuals/stretch_contrast_cost_function.h"

#include <Eigen/Core>
#include <cmath>

#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {
namespace {

using Eigen::Vector3d;

// The residual and Jacobian of both arities: `lengths` holds |ab| and then
// |ac|, |bc| for each of the `apexes` blocks after a and b.
bool EvaluateStretch(double const* const* parameters, const double* lengths,
                     int apexes, double weight, double* residual,
                     double** jacobians) {
  const Vector3d a = Eigen::Map<const Vector3d>(parameters[0]);
  const Vector3d b = Eigen::Map<const Vector3d>(parameters[1]);
  const Vector3d ab = b - a;
  const double l_ab2 = ab.squaredNorm();
  if (!(l_ab2 > 0)) return false;
  const double mean = 1.0 / (2 * apexes);
  double r = 0.5 * std::log(l_ab2) - std::log(lengths[0]);
  Vector3d d_a = -ab / l_ab2, d_b = ab / l_ab2;
  Vector3d d_c[2];
  for (int k = 0; k < apexes; ++k) {
    const Vector3d c = Eigen::Map<const Vector3d>(parameters[2 + k]);
    const Vector3d ac = c - a, bc = c - b;
    const double l_ac2 = ac.squaredNorm(), l_bc2 = bc.squaredNorm();
    if (!(l_ac2 > 0) || !(l_bc2 > 0)) return false;
    r -= mean * (0.5 * std::log(l_ac2) - std::log(lengths[1 + 2 * k]) +
                 0.5 * std::log(l_bc2) - std::log(lengths[2 + 2 * k]));
    d_a += mean * ac / l_ac2;
    d_b += mean * bc / l_bc2;
    d_c[k] = -mean * (ac / l_ac2 + bc / l_bc2);
  }
  residual[0] = weight * r;
  if (jacobians == nullptr) return true;
  auto put = [&](int block, const Vector3d& d) {
    if (jacobians[block] == nullptr) return;
    for (int i = 0; i < 3; ++i) jacobians[block][i] = weight * d[i];
  };
  put(0, d_a);
  put(1, d_b);
  for (int k = 0; k < apexes; ++k) put(2 + k, d_c[k]);
  return true;
}

}  // namespace

bool StretchContrastCostFunction<2>::Evaluate(double const* const* parameters,
                                              double* residuals,
                                              double** jacobians) const {
  return EvaluateStretch(parameters, lengths_.data(), 2, weight_, residuals,
                         jacobians);
}

bool StretchContrastCostFunction<1>::Evaluate(double const* const* parameters,
                                              double* residuals,
                                              double** jacobians) const {
  return EvaluateStretch(parameters, lengths_.data(), 1, weight_, residuals,
                         jacobians);
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const StretchContrastCostFunction<2>> analytic) {
  return internal::NumericTwin<1, 3, 3, 3, 3>(std::move(analytic));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const StretchContrastCostFunction<1>> analytic) {
  return internal::NumericTwin<1, 3, 3, 3>(std::move(analytic));
}

}  // namespace cdsp
