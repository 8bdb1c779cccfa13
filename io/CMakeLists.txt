cdsp_add_module(io
  INTERNAL_HEADERS mesh_formats.h text_scanner.h
  DEPENDS cdsp::core)
