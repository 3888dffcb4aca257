fclass_add_module(core
  SOURCES error.cpp units.cpp heap_setup.cpp
  PUBLIC_DEPS Eigen3::Eigen)
