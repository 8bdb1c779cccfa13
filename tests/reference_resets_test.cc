// The one-solve metric evolution's parts: the constant cost, the reset
// callback, and the order in which Ceres calls an evaluation callback,
// which the reset relies on.
#include "cdsp/solver/reference_resets.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/solver/shape_energy.h"

namespace cdsp {
namespace {

// Rosenbrock's valley on the first two coordinates of a 3-vector: curved
// enough that LM from far away has steps refused as well as taken.
struct Valley : ceres::SizedCostFunction<2, 3> {
  bool Evaluate(double const* const* p, double* r,
                double** jacobians) const override {
    const double* x = p[0];
    r[0] = 10 * (x[1] - x[0] * x[0]);
    r[1] = 1 - x[0];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      double* j = jacobians[0];
      j[0] = -20 * x[0], j[1] = 10, j[2] = 0;
      j[3] = -1, j[4] = 0, j[5] = 0;
    }
    return true;
  }
};

// What the callback sees, and which iterations Ceres took.
struct Recorder : ceres::EvaluationCallback, ceres::IterationCallback {
  std::vector<std::pair<bool, bool>> calls;  // (jacobians, new_point)
  std::vector<std::size_t> calls_at_iteration;
  std::vector<bool> successful;
  void PrepareForEvaluation(bool jacobians, bool new_point) override {
    calls.emplace_back(jacobians, new_point);
  }
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    calls_at_iteration.push_back(calls.size());
    successful.push_back(summary.step_is_successful);
    return ceres::SOLVER_CONTINUE;
  }
};

TEST(CeresEvaluationCallback, AnAcceptedPointGetsItsJacobiansWithoutANewPoint) {
  // ReferenceResets moves the reference at the call for Jacobians at a
  // point already evaluated: Ceres 2.1 makes it once after each accepted
  // step and never after a refused one. Should an upgrade change that, the
  // one solve would reset at other points; this test says so first.
  double x[3] = {-1.2, 1, 0};
  Recorder recorder;
  ceres::Problem::Options problem_options;
  problem_options.evaluation_callback = &recorder;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new Valley, nullptr, x);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.initial_trust_region_radius = 1e4;
  options.callbacks.push_back(&recorder);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable());
  EXPECT_NEAR(x[0], 1, 1e-6);
  // The start: residuals and Jacobians at a new point.
  ASSERT_GE(recorder.calls.size(), 1u);
  EXPECT_EQ(recorder.calls[0], std::make_pair(true, true));
  EXPECT_EQ(recorder.calls_at_iteration[0], 1u);
  // Each iteration: the trial point's residuals; then, if it was taken, its
  // Jacobians without a new point.
  int taken = 0, refused = 0;
  for (std::size_t k = 1; k < recorder.successful.size(); ++k) {
    SCOPED_TRACE(k);
    const std::size_t first = recorder.calls_at_iteration[k - 1];
    const std::size_t count = recorder.calls_at_iteration[k] - first;
    ASSERT_EQ(count, recorder.successful[k] ? 2u : 1u);
    EXPECT_EQ(recorder.calls[first], std::make_pair(false, true));
    if (recorder.successful[k]) {
      EXPECT_EQ(recorder.calls[first + 1], std::make_pair(true, false));
    }
    (recorder.successful[k] ? taken : refused)++;
  }
  EXPECT_GT(taken, 5);
  EXPECT_GT(refused, 2);  // the far start makes LM refuse some steps
}

TEST(ConstantCost, IsItsCostWithAZeroJacobianAndNeverNegative) {
  ConstantCost constant;
  EXPECT_TRUE(constant.Add(4.5));
  double x[3] = {1, 2, 3}, r = 0, j[3] = {7, 7, 7};
  const double* parameters[] = {x};
  double* jacobians[] = {j};
  ASSERT_TRUE(constant.Evaluate(parameters, &r, jacobians));
  EXPECT_DOUBLE_EQ(0.5 * r * r, 4.5);
  EXPECT_EQ(j[0] + j[1] + j[2], 0);
  EXPECT_FALSE(constant.Add(-5));  // would be −0.5
  EXPECT_EQ(constant.cost(), 4.5);
  EXPECT_TRUE(constant.Add(-4.5));
  EXPECT_EQ(constant.cost(), 0);
  EXPECT_FALSE(constant.Add(std::nan("")));
}

// A torus pulled towards κ × 0.8 inside a problem with the resets' constant.
struct ResetScene {
  Mesh torus = Torus(3, 1, 16, 8).mesh;
  ShapeEnergy energy{torus, {Scaled(torus)}};
  std::vector<double> x = torus.positions;
  ceres::Problem problem;
  ConstantCost* offset = new ConstantCost;
  ReferenceResets resets{energy, x.data(), 2, nullptr};

  ResetScene() {
    resets.Attach(energy.AddTo(problem, x.data()), offset);
    problem.AddResidualBlock(offset, nullptr, x.data());
  }
  static TargetField Scaled(const Mesh& mesh) {
    TargetField t = MeshCurvatureTargets(mesh);
    ScaleCurvature(t, 0.8);
    return t;
  }
  double Cost() {
    double cost = 0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                     nullptr);
    return cost;
  }
  // Moves every vertex as an accepted step would.
  void Step(double by) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] *= 1 + by;
  }
};

TEST(ReferenceResets, EveryStepsAcceptedTheReferenceMovesAndTheCostStays) {
  ResetScene s;
  int ends = 0;
  s.resets.set_end_outer([&ends] { return ResetDecision{++ends < 3, 1}; });
  s.resets.StartAt(s.Cost());  // the constant holds the initial energy
  EXPECT_NEAR(s.resets.offset(), s.Cost() / 2, 1e-12 * s.Cost());
  // Calls that are no accepted point change nothing.
  s.Step(0.01);
  const double before = s.Cost();
  s.resets.PrepareForEvaluation(false, true);
  s.resets.PrepareForEvaluation(true, true);
  EXPECT_EQ(s.resets.accepted_since_reset(), 0);
  // The first accepted point of two: no reset yet.
  s.resets.PrepareForEvaluation(true, false);
  EXPECT_EQ(s.resets.accepted_since_reset(), 1);
  EXPECT_EQ(ends, 0);
  EXPECT_EQ(s.Cost(), before);
  // The second: the outer iteration ends, the reference moves to the point
  // (the metric and displacement terms vanish there) and the constant
  // takes up the change, so the cost Ceres holds for the point stays true.
  const double offset = s.resets.offset();
  s.resets.PrepareForEvaluation(true, false);
  EXPECT_EQ(ends, 1);
  EXPECT_EQ(s.resets.accepted_since_reset(), 0);
  EXPECT_EQ(s.resets.offset_before_reset(), offset);
  EXPECT_NE(s.resets.offset(), offset);
  EXPECT_NEAR(s.Cost(), before, 1e-9 * before);
  EXPECT_FALSE(s.resets.finished());
  // Two more accepted points end the next outer iteration, whose decision
  // is to stop: the reference stays, and the solve is to end.
  s.Step(0.01);
  const double last = s.Cost();
  s.resets.PrepareForEvaluation(true, false);
  s.resets.PrepareForEvaluation(true, false);
  EXPECT_EQ(ends, 2);
  s.resets.PrepareForEvaluation(true, false);
  s.resets.PrepareForEvaluation(true, false);
  EXPECT_EQ(ends, 3);
  EXPECT_TRUE(s.resets.finished());
  EXPECT_FALSE(s.resets.restart());
  // Finished: nothing moves any more.
  s.resets.PrepareForEvaluation(true, false);
  s.resets.PrepareForEvaluation(true, false);
  EXPECT_EQ(ends, 3);
  EXPECT_NEAR(s.Cost(), last, 1e-9 * last);
}

TEST(ReferenceResets, AThrowingDecisionEndsTheSolveAndIsRethrown) {
  ResetScene s;
  s.resets.set_end_outer([]() -> ResetDecision {
    throw std::runtime_error("the decision failed");
  });
  s.resets.StartAt(s.Cost());
  s.resets.PrepareForEvaluation(true, false);
  s.resets.PrepareForEvaluation(true, false);
  EXPECT_TRUE(s.resets.finished());
  EXPECT_THROW(s.resets.RethrowAnyError(), std::runtime_error);
}

}  // namespace
}  // namespace cdsp
