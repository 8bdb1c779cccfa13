# Pictures: curvature plots (coloured PLY, PNG, SVG histogram), shaded
# off-screen renders (OSMesa) and the before/after strips.
cdsp_add_module(render
  SOURCES bitmap_font.cc curvature_plots.cc edit_figure.cc image.cc mesh_render.cc
  HEADERS bitmap_font.h curvature_plots.h edit_figure.h image.h mesh_render.h
  DEPENDS cdsp::curvature cdsp::io PRIVATE OSMesa::OSMesa PNG::PNG)
