# cdsp::blas ahead of Ceres: whatever links the residuals gets OpenBLAS's
# dgemm_ for CHOLMOD (see tests/blas_link_test.cc).
cdsp_add_module(residuals
  DEPENDS cdsp::curvature cdsp::blas Ceres::ceres)
