cdsp_add_module(solver
  SOURCES reconstruction.cc shape_energy.cc vertex_ordering.cc
  HEADERS reconstruction.h shape_energy.h vertex_ordering.h
  DEPENDS cdsp::residuals cdsp::curvature CHOLMOD::CHOLMOD)
