cdsp_add_module(core
  INTERNAL_HEADERS disjoint_sets.h edge_incidence.h
  DEPENDS Eigen3::Eigen)
