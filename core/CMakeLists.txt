cdsp_add_module(core
  SOURCES
    denoising.cc discrete_geometry.cc edge_incidence.cc format.cc mesh_geometry.cc
    mesh_topology.cc procedural_shapes.cc shape_sanity.cc statistics.cc vertex_selection.cc
  HEADERS
    denoising.h discrete_geometry.h enum_names.h errors.h format.h mesh.h mesh_geometry.h
    mesh_topology.h procedural_shapes.h shape_sanity.h statistics.h vertex_selection.h
  INTERNAL_HEADERS disjoint_sets.h edge_incidence.h
  DEPENDS Eigen3::Eigen)
