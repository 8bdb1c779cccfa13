#include "cdsp/core/discrete_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cdsp/core/mesh_geometry.h"

namespace cdsp {
namespace {

// Hinge over the x axis: face (p, q, r) in the xy-plane (normal +z), the
// other face folded down by `fold` radians about the edge (convex for
// fold > 0).
Hinge FoldedHinge(double fold) {
  return {{0, 0, 0},
          {1, 0, 0},
          {0.3, 1, 0},
          {0.6, -std::cos(fold), -std::sin(fold)}};
}

TEST(DihedralAngle, SignAndMagnitudeWithoutAngleLimits) {
  for (double fold : {0.0, 0.3, 1.2, kPi / 2, 2.5, -0.4, -2.9}) {
    double beta;
    ASSERT_TRUE(DihedralAngle(FoldedHinge(fold), &beta));
    EXPECT_NEAR(beta, fold, 1e-14) << fold;
  }
}

TEST(DihedralAngle, DegenerateFacesAreReported) {
  double beta = 7;
  Hinge hinge = FoldedHinge(0.5);
  hinge.r = {2, 0, 0};  // on the edge's line
  EXPECT_FALSE(DihedralAngle(hinge, &beta));
  Eigen::Vector3d gradient[4];
  EXPECT_FALSE(DihedralAngleGradient(hinge, &beta, gradient));
  EXPECT_EQ(beta, 7);
}

// Central differences of `f` with respect to each coordinate of `points`.
template <typename F>
std::vector<Eigen::Vector3d> NumericGradient(
    F f, std::vector<Eigen::Vector3d> points, double h) {
  std::vector<Eigen::Vector3d> gradient(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double saved = points[i][c];
      points[i][c] = saved + h;
      const double plus = f(points);
      points[i][c] = saved - h;
      const double minus = f(points);
      points[i][c] = saved;
      gradient[i][c] = (plus - minus) / (2 * h);
    }
  }
  return gradient;
}

TEST(DihedralAngleGradient, MatchesCentralDifferences) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    // Random hinges, some folded past 90 degrees.
    const double fold = 3 * uniform(random);
    Hinge hinge = FoldedHinge(fold);
    for (Eigen::Vector3d* p : {&hinge.p, &hinge.q, &hinge.r, &hinge.s})
      *p += 0.2 *
            Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
    double beta;
    Eigen::Vector3d analytic[4];
    ASSERT_TRUE(DihedralAngleGradient(hinge, &beta, analytic));
    const auto numeric = NumericGradient(
        [](const std::vector<Eigen::Vector3d>& x) {
          double b;
          DihedralAngle({x[0], x[1], x[2], x[3]}, &b);
          return b;
        },
        {hinge.p, hinge.q, hinge.r, hinge.s}, 1e-6);
    double scale = 0;
    for (const auto& g : numeric) scale = std::max(scale, g.norm());
    for (int j = 0; j < 4; ++j)
      EXPECT_LE((analytic[j] - numeric[j]).norm(), 1e-7 * scale)
          << trial << " vertex " << j;
  }
}

TEST(TriangleAreaGradient, MatchesCentralDifferences) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Eigen::Vector3d> t(3);
    for (auto& p : t)
      p = Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
    double area;
    Eigen::Vector3d analytic[3];
    ASSERT_TRUE(TriangleAreaGradient(t[0], t[1], t[2], &area, analytic));
    EXPECT_DOUBLE_EQ(area, TriangleArea(t[0], t[1], t[2]));
    const auto numeric = NumericGradient(
        [](const std::vector<Eigen::Vector3d>& x) {
          return TriangleArea(x[0], x[1], x[2]);
        },
        t, 1e-6);
    for (int j = 0; j < 3; ++j)
      EXPECT_LE((analytic[j] - numeric[j]).norm(), 1e-8);
  }
}

}  // namespace
}  // namespace cdsp
