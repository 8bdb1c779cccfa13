cdsp_add_module(solver
  SOURCES reconstruction.cc
  HEADERS reconstruction.h
  DEPENDS cdsp::residuals cdsp::curvature)
