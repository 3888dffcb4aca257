fclass_add_module(parts
  SOURCES
    point_grid.cpp
    trimmed_range.cpp
    quadric_fit.cpp
    circle_fit.cpp
    part_fitting.cpp
    region_merging.cpp
    part_relations.cpp
    blobs.cpp
    containers.cpp
    space_oracle.cpp
    cross_splitting.cpp
    pixel_footprint.cpp
    segment_scan.cpp
    segmentation_score.cpp
  PUBLIC_DEPS fclass::lowlevel fclass::io fclass::core Eigen3::Eigen)
# The fits' inner loops take square roots; with errno to set for a negative argument
# the compiler cannot vectorize them. Nothing here reads errno, and the values are the
# same (the vector square root is correctly rounded too).
target_compile_options(fclass_parts PRIVATE -fno-math-errno)
