cdsp_add_module(curvature
  SOURCES
    curvature_edits.cc curvature_field.cc curvature_tensor.cc edit_table.cc regions.cc score.cc
  HEADERS
    curvature_edits.h curvature_field.h curvature_tensor.h edit_table.h regions.h score.h
  DEPENDS cdsp::core Threads::Threads)
