# CGAL's isotropic remeshing (a well-shaped working mesh for a poor input)
# and closest points on a surface (how the solve moves between the two).
# CGAL is header-only here: nothing of it reaches the public headers.
cdsp_add_module(cgal
  INTERNAL_HEADERS cgal_surface.h
  DEPENDS cdsp::core PRIVATE CGAL::CGAL)
