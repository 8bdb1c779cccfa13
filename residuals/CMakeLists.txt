# cdsp::blas ahead of Ceres: whatever links the residuals gets OpenBLAS's
# dgemm_ for CHOLMOD (see tests/blas_link_test.cc).
cdsp_add_module(residuals
  SOURCES
    conformal_cost_function.cc curvature_cost_function.cc
    displacement_cost_function.cc isometric_cost_function.cc orientation_guard.cc
  HEADERS
    conformal_cost_function.h curvature_cost_function.h
    displacement_cost_function.h isometric_cost_function.h numeric_twin.h
    orientation_guard.h
  DEPENDS cdsp::curvature cdsp::blas Ceres::ceres)
