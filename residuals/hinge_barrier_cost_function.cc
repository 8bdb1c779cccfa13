#include "cdsp/residuals/hinge_barrier_cost_function.h"

#include <Eigen/Geometry>
#include <cmath>

#include "cdsp/residuals/barrier.h"
#include "cdsp/residuals/numeric_twin.h"

namespace cdsp {
namespace {

using Vector = Eigen::Vector3d;

// ∂(n̂ · m̂)/∂n for unit m̂: the part of m̂ across n̂, over |n|.
Vector CosineGradient(const Vector& n, const Vector& m_unit, double norm) {
  const Vector n_unit = n / norm;
  return (m_unit - n_unit.dot(m_unit) * n_unit) / norm;
}

// The gradient g of a scalar with respect to the normal n = (b − a) × (c − a)
// of a face, taken to its corners: ∂/∂b = (c − a) × g, ∂/∂c = g × (b − a),
// ∂/∂a = −(∂/∂b + ∂/∂c).
void ToCorners(const Vector& g, const Vector& a, const Vector& b,
               const Vector& c, Vector* da, Vector* db, Vector* dc) {
  *db = (c - a).cross(g);
  *dc = g.cross(b - a);
  *da = -(*db + *dc);
}

}  // namespace

HingeBarrierCostFunction::HingeBarrierCostFunction(double onset_angle,
                                                   double limit_angle,
                                                   double weight)
    : cos_limit_(std::cos(limit_angle)),
      cos_range_(std::cos(onset_angle) - std::cos(limit_angle)),
      weight_(weight) {}

bool HingeBarrierCostFunction::Evaluate(double const* const* parameters,
                                        double* residuals,
                                        double** jacobians) const {
  const Vector from(parameters[0]), to(parameters[1]), opposite0(parameters[2]),
      opposite1(parameters[3]);
  const Vector n0 = (to - from).cross(opposite0 - from);
  const Vector n1 = (from - to).cross(opposite1 - to);
  const double norm0 = n0.norm(), norm1 = n1.norm();
  if (!(norm0 > 0 && norm1 > 0)) return false;
  const double cosine = n0.dot(n1) / (norm0 * norm1);
  const double t = (cosine - cos_limit_) / cos_range_;
  if (!(t > 0)) return false;
  residuals[0] = internal::BarrierValue(weight_, t);
  if (jacobians == nullptr) return true;
  // dr/dcos θ = w ψ'(t) / (cos θ_onset − cos θ_limit).
  const double slope = internal::BarrierSlope(weight_, t) / cos_range_;
  Vector d[4], e[4];
  ToCorners(slope * CosineGradient(n0, n1 / norm1, norm0), from, to, opposite0,
            &d[0], &d[1], &d[2]);
  ToCorners(slope * CosineGradient(n1, n0 / norm0, norm1), to, from, opposite1,
            &e[1], &e[0], &e[3]);
  d[3].setZero();
  e[2].setZero();
  for (int block = 0; block < 4; ++block) {
    if (jacobians[block] == nullptr) continue;
    Eigen::Map<Vector> jacobian(jacobians[block]);
    jacobian = d[block] + e[block];
  }
  return true;
}

std::unique_ptr<ceres::CostFunction> NumericHingeBarrierCostFunction(
    double onset_angle, double limit_angle, double weight) {
  return internal::NumericTwin<1, 3, 3, 3, 3>(
      std::make_shared<HingeBarrierCostFunction>(onset_angle, limit_angle,
                                                 weight));
}

}  // namespace cdsp
