fclass_add_module(core
  SOURCES error.cpp units.cpp memory_reuse.cpp
  PUBLIC_DEPS Eigen3::Eigen)
