cdsp_add_module(curvature
  DEPENDS cdsp::core Threads::Threads)
