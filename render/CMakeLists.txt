# Pictures: curvature plots (coloured PLY, PNG, SVG histogram), shaded
# off-screen renders (OSMesa) and the before/after strips.
cdsp_add_module(render
  DEPENDS cdsp::curvature cdsp::io PRIVATE OSMesa::OSMesa PNG::PNG)
