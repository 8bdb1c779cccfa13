#include "cdsp/solver/reference_resets.h"

#include <algorithm>
#include <cmath>

namespace cdsp {

bool ConstantCost::Evaluate(double const* const* /*parameters*/,
                            double* residuals, double** jacobians) const {
  residuals[0] = std::sqrt(2 * cost_);
  if (jacobians != nullptr && jacobians[0] != nullptr)
    std::fill(jacobians[0], jacobians[0] + 3, 0.0);
  return true;
}

bool ConstantCost::Add(double change) {
  if (!(cost_ + change >= 0)) return false;
  cost_ += change;
  return true;
}

ReferenceResets::ReferenceResets(const ShapeEnergy& energy, double* x,
                                 int steps, ceres::EvaluationCallback* guard)
    : energy_(energy), x_(x), steps_(steps), guard_(guard) {}

void ReferenceResets::Attach(EnergyBlocks terms, ConstantCost* offset) {
  terms_ = std::move(terms);
  offset_ = offset;
}

void ReferenceResets::StartAt(double cost) {
  offset_->Add(cost - offset_->cost());
}

void ReferenceResets::PrepareForEvaluation(bool jacobians, bool new_point) {
  if (guard_ != nullptr) guard_->PrepareForEvaluation(jacobians, new_point);
  if (!jacobians || new_point || finished_ || !end_outer_) return;
  if (++accepted_ < steps_) return;
  accepted_ = 0;
  offset_before_reset_ = offset_->cost();
  ResetDecision decision;
  try {  // not through Ceres: the solve ends, and the caller rethrows
    decision = end_outer_();
  } catch (...) {
    error_ = std::current_exception();
  }
  if (!decision.go_on) {
    finished_ = true;
    return;
  }
  Mesh reference = energy_.mesh();
  reference.positions.assign(x_, x_ + reference.positions.size());
  double change = 0;
  if (!energy_.SetReference(terms_, reference, decision.metric_scale,
                            &change) ||
      !offset_->Add(-change))
    finished_ = restart_ = true;
}

void ReferenceResets::RethrowAnyError() const {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace cdsp
