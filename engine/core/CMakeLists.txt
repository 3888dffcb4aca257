fclass_add_module(core
  SOURCES error.cpp units.cpp
  PUBLIC_DEPS Eigen3::Eigen)
