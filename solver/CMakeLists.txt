cdsp_add_module(solver
  SOURCES reconstruction.cc vertex_ordering.cc
  HEADERS reconstruction.h vertex_ordering.h
  DEPENDS cdsp::residuals cdsp::curvature CHOLMOD::CHOLMOD)
