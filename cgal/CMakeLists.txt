# CGAL's isotropic remeshing: a well-shaped copy of a poor input's surface.
# CGAL is header-only here: nothing of it reaches the public headers.
cdsp_add_module(cgal
  INTERNAL_HEADERS cgal_surface.h
  DEPENDS cdsp::core PRIVATE CGAL::CGAL)
