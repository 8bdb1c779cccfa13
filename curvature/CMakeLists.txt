cdsp_add_module(curvature
  SOURCES edge_incidence.cc procedural_shapes.cc
  HEADERS errors.h mesh.h edge_incidence.h procedural_shapes.h
  DEPENDS Eigen3::Eigen)
