#ifndef CDSP_SOLVER_REFERENCE_RESETS_H_
#define CDSP_SOLVER_REFERENCE_RESETS_H_

// The metric evolution inside one Ceres solve (ReconstructionOptions::
// single_solve): the evaluation callback that moves the energy's reference
// after accepted steps, and the constant cost that keeps the energy Ceres
// sees continuous across the move.

#include <ceres/ceres.h>

#include <exception>
#include <functional>

#include "cdsp/solver/shape_energy.h"

namespace cdsp {

/// A constant cost C on one parameter block, with a zero Jacobian.
class ConstantCost : public ceres::SizedCostFunction<1, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  double cost() const { return cost_; }
  /// Adds `change` to C unless that would take it below 0 (½ r² ≥ 0);
  /// returns whether it did.
  bool Add(double change);

 private:
  double cost_ = 0;
};

/// What ends an outer iteration inside a single solve: whether the
/// evolution goes on, and with which metric weight.
struct ResetDecision {
  bool go_on = false;
  double metric_scale = 1;
};

/// Ceres evaluates the Jacobian at each accepted point without a new
/// evaluation point; there, every `steps` accepted steps, the outer
/// iteration ends (`end_outer`) and the reference moves to the point
/// (ShapeEnergy::SetReference). The constant cost takes up the energy's
/// change, so that the cost Ceres holds for the point stays true. The move
/// can raise the energy (the curvature terms' weights follow the
/// reference's areas), so the constant starts at the solve's initial
/// energy (`StartAt`); should a rise ever exceed what it holds, or the new
/// reference need a hinge barrier the problem lacks, the solve ends there
/// (`restart`) and a new problem goes on. Chains the fold guard's callback.
class ReferenceResets : public ceres::EvaluationCallback {
 public:
  /// `x` is the problem's position buffer (Ceres copies each evaluation
  /// point there before calling back); `guard` may be null.
  ReferenceResets(const ShapeEnergy& energy, double* x, int steps,
                  ceres::EvaluationCallback* guard);

  /// The problem's terms and its constant cost, once they are added.
  void Attach(EnergyBlocks terms, ConstantCost* offset);
  void set_end_outer(std::function<ResetDecision()> end_outer) {
    end_outer_ = std::move(end_outer);
  }
  /// Sets the constant before the solve.
  void StartAt(double cost);

  void PrepareForEvaluation(bool jacobians, bool new_point) override;

  /// The evolution ended inside the solve (or needs a new problem).
  bool finished() const { return finished_; }
  /// What `end_outer` threw, which ended the solve, if anything.
  void RethrowAnyError() const;
  bool restart() const { return restart_; }
  /// Accepted steps since the last outer iteration ended.
  int accepted_since_reset() const { return accepted_; }
  /// The constant cost Ceres' costs include, now and before the last reset.
  double offset() const { return offset_ != nullptr ? offset_->cost() : 0; }
  double offset_before_reset() const { return offset_before_reset_; }

 private:
  const ShapeEnergy& energy_;
  double* x_;
  int steps_;
  ceres::EvaluationCallback* guard_;
  EnergyBlocks terms_;
  ConstantCost* offset_ = nullptr;
  std::function<ResetDecision()> end_outer_;
  int accepted_ = 0;
  double offset_before_reset_ = 0;
  bool finished_ = false, restart_ = false;
  std::exception_ptr error_;
};

}  // namespace cdsp

#endif  // CDSP_SOLVER_REFERENCE_RESETS_H_
