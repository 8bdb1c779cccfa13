cdsp_add_module(io
  SOURCES
    file_access.cc mesh_io.cc mesh_statistics.cc mesh_validation.cc
    obj_off_formats.cc openmesh_conversion.cc ply_format.cc stl_format.cc
  HEADERS
    file_access.h io_errors.h mesh_io.h mesh_statistics.h mesh_validation.h
    openmesh_conversion.h
  DEPENDS cdsp::curvature OpenMeshCore)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(cdsp_io PUBLIC _USE_MATH_DEFINES)
cdsp_openmesh_sources(openmesh_conversion.cc)
