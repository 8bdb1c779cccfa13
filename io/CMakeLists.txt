cdsp_add_module(io
  SOURCES
    file_access.cc mesh_io.cc mesh_statistics.cc mesh_validation.cc
    obj_off_formats.cc ply_format.cc stl_format.cc
  HEADERS
    file_access.h io_errors.h mesh_io.h mesh_statistics.h mesh_validation.h
  INTERNAL_HEADERS mesh_formats.h text_scanner.h
  DEPENDS cdsp::core)
