cdsp_add_module(core
  DEPENDS Eigen3::Eigen)
