cdsp_add_module(solver
  SOURCES process_memory.cc reconstruction.cc shape_energy.cc vertex_ordering.cc
  HEADERS process_memory.h reconstruction.h shape_energy.h vertex_ordering.h
  DEPENDS cdsp::residuals cdsp::curvature CHOLMOD::CHOLMOD)
