cdsp_add_module(curvature
  SOURCES
    curvature_field.cc curvature_tensor.cc discrete_geometry.cc
    edge_incidence.cc mesh_topology.cc procedural_shapes.cc regions.cc
  HEADERS
    curvature_field.h curvature_tensor.h discrete_geometry.h edge_incidence.h
    errors.h mesh.h mesh_topology.h procedural_shapes.h regions.h
  DEPENDS Eigen3::Eigen)
