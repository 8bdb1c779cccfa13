cdsp_add_module(io
  SOURCES
    bitmap_font.cc curvature_plots.cc edit_figure.cc file_access.cc image.cc json_writer.cc mesh_io.cc mesh_render.cc mesh_statistics.cc mesh_validation.cc
    obj_off_formats.cc openmesh_conversion.cc ply_format.cc stl_format.cc
  HEADERS
    bitmap_font.h curvature_plots.h edit_figure.h file_access.h image.h io_errors.h json_writer.h mesh_io.h mesh_render.h mesh_statistics.h mesh_validation.h
    openmesh_conversion.h
  DEPENDS cdsp::curvature OpenMeshCore PRIVATE OpenMeshTools OSMesa::OSMesa PNG::PNG)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(cdsp_io_library PUBLIC _USE_MATH_DEFINES)
cdsp_openmesh_sources(openmesh_conversion.cc)
