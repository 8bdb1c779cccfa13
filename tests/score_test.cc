#include "cdsp/curvature/score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_edits.h"

namespace cdsp {
namespace {

TEST(Score, TargetErrorsAreEachVertexsDistanceFromItsTargets) {
  TargetField t;
  t.k1 = {2, 2, 2, 5};
  t.k2 = {0, 0, 0, 1};
  t.mask = {kTargetK1 | kTargetK2, kTargetK1, 0, kTargetK2};
  CurvatureField achieved;
  achieved.k1 = {5, 1, 9, 9};
  achieved.k2 = {4, 7, 9, 4};
  const std::vector<double> errors = TargetErrors(t, achieved);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_DOUBLE_EQ(errors[0], 5);  // sqrt(3² + 4²)
  EXPECT_DOUBLE_EQ(errors[1], 1);  // κ2 has no target there
  EXPECT_EQ(errors[2], 0);         // no target at all
  EXPECT_DOUBLE_EQ(errors[3], 3);
  achieved.k1.pop_back();
  achieved.k2.pop_back();
  EXPECT_THROW(TargetErrors(t, achieved), InvalidInputError);
}

TEST(Score, Equation16) {
  TargetField t;
  t.k1 = {2, 2, 2};
  t.k2 = {0, 0, 0};
  t.mask = {kTargetK1 | kTargetK2, kTargetK1 | kTargetK2, 0};  // none at 2
  CurvatureField original, achieved;
  original.k1 = {1, 1, 1};
  original.k2 = {0, 0, 0};
  achieved.k1 = {2, 1.5, 9};
  achieved.k2 = {0, 0.5, 9};
  const std::vector<double> areas = {1, 3, 100};
  const Score score = ComputeScore({t}, {original}, {achieved}, areas);
  // Numerator: 1·0 + 3·(0.25 + 0.25); denominator: 1·1 + 3·1.
  EXPECT_DOUBLE_EQ(score.per_scale[0].achieved_error, 1.5);
  EXPECT_DOUBLE_EQ(score.per_scale[0].initial_error, 4);
  EXPECT_DOUBLE_EQ(score.per_scale[0].sigma(), 1 - 1.5 / 4);
  EXPECT_DOUBLE_EQ(score.overall.sigma(), 1 - 1.5 / 4);
  // Met everywhere: σ = 1; unchanged: σ = 0.
  EXPECT_EQ(ComputeScore({t}, {original}, {original}, areas).overall.sigma(),
            0);
  CurvatureField met = original;
  met.k1 = {2, 2, 1};
  EXPECT_EQ(ComputeScore({t}, {original}, {met}, areas).overall.sigma(), 1);
  // Two scales add up.
  TargetField coarse = t;
  coarse.radius = 1;
  CurvatureField original_coarse = original, achieved_coarse = achieved;
  original_coarse.radius = achieved_coarse.radius = 1;
  const Score both = ComputeScore({t, coarse}, {original, original_coarse},
                                  {achieved, achieved_coarse}, areas);
  EXPECT_DOUBLE_EQ(both.overall.achieved_error, 3);
  EXPECT_DOUBLE_EQ(both.overall.initial_error, 8);
  EXPECT_THROW(ComputeScore({t, coarse}, {original, original},
                            {achieved, achieved}, areas),
               InvalidInputError);
  // Targets equal to the original: σ undefined.
  TargetField same = t;
  same.k1 = {1, 1, 1};
  same.mask = {kTargetK1 | kTargetK2, kTargetK1 | kTargetK2,
               kTargetK1 | kTargetK2};
  EXPECT_FALSE(
      ComputeScore({same}, {original}, {original}, areas).overall.defined());
}

}  // namespace
}  // namespace cdsp
