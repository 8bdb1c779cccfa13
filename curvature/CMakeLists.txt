cdsp_add_module(curvature
  SOURCES
    curvature_edits.cc curvature_field.cc curvature_tensor.cc discrete_geometry.cc
    edge_incidence.cc mesh_topology.cc procedural_shapes.cc regions.cc score.cc
  HEADERS
    curvature_edits.h curvature_field.h curvature_tensor.h discrete_geometry.h edge_incidence.h
    errors.h mesh.h mesh_topology.h procedural_shapes.h regions.h score.h
  DEPENDS Eigen3::Eigen Threads::Threads)
