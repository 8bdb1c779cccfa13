# cdsp::blas ahead of Ceres: whatever links the residuals gets OpenBLAS's
# dgemm_ for CHOLMOD (see tests/blas_link_test.cc).
cdsp_add_module(residuals
  SOURCES
    angle_barrier_cost_function.cc conformal_cost_function.cc curvature_cost_function.cc
    displacement_cost_function.cc fold_guard.cc hinge_barrier_cost_function.cc
    isometric_cost_function.cc
  HEADERS
    angle_barrier_cost_function.h barrier.h conformal_cost_function.h corner_residuals.h curvature_cost_function.h
    displacement_cost_function.h fold_guard.h hinge_barrier_cost_function.h
    isometric_cost_function.h numeric_twin.h
  DEPENDS cdsp::curvature cdsp::blas Ceres::ceres)
