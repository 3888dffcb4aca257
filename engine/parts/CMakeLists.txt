fclass_add_module(parts
  SOURCES
    point_grid.cpp
    quadric_fit.cpp
    part_fitting.cpp
    space_oracle.cpp
  PUBLIC_DEPS fclass::core Eigen3::Eigen)
