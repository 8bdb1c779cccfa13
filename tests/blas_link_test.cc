// CHOLMOD's dense kernels and Ceres' LAPACK path call dgemm_ and friends;
// the first loaded library that defines a symbol serves every caller.
// Debian's Ceres package drags in both ATLAS (libf77blas, libatlas) and the
// system BLAS; cdsp::blas puts OpenBLAS first on the link line and keeps it
// there. This program links like a cdsp program (cdsp::blas, then Ceres)
// and runs both solver paths, so that everything they need is linked.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "cli/symbol_probe.h"

namespace cdsp {
namespace {

struct Parabola {
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = x[0] * x[0] - 2.0;
    residual[1] = x[1] - x[0];
    return true;
  }
};

double SolveWith(ceres::LinearSolverType solver) {
  double x[2] = {1, 1};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Parabola, 2, 2>(new Parabola), nullptr,
      x);
  ceres::Solver::Options options;
  options.linear_solver_type = solver;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.dense_linear_algebra_library_type = ceres::LAPACK;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return x[0];
}

TEST(BlasLink, OpenBlasServesDgemmInASolverProgram) {
  EXPECT_NEAR(SolveWith(ceres::SPARSE_NORMAL_CHOLESKY), std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(SolveWith(ceres::DENSE_NORMAL_CHOLESKY), std::sqrt(2.0), 1e-6);
  // CHOLMOD is loaded, and the BLAS it calls is OpenBLAS.
  EXPECT_FALSE(program::LibraryServingSymbol("cholmod_analyze").empty());
  const std::string library = program::LibraryServingSymbol("dgemm_");
  EXPECT_NE(library.find("openblas"), std::string::npos) << library;
  EXPECT_EQ(program::LibraryServingSymbol("dpotrf_").find("atlas"),
            std::string::npos);
}

}  // namespace
}  // namespace cdsp
