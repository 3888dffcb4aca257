fclass_add_module(lowlevel
  SOURCES
    low_level.cpp
    low_level_options.cpp
    neighbourhood.cpp
    support_plane.cpp
    cluster_refinement.cpp
    object_isolation.cpp
    object_frame.cpp
    normals.cpp
    jump_edges.cpp
    crease_edges.cpp
    region_growing.cpp
    stick_splitting.cpp
    level_face_splitting.cpp
    point_spread.cpp
    pixel_hull.cpp
    region_graph.cpp
  PUBLIC_DEPS fclass::io fclass::core Eigen3::Eigen
  PRIVATE_DEPS ${PCL_KDTREE_LIBRARIES} ${PCL_COMMON_LIBRARIES})
# PCL (k-d tree for unorganized scans) stays private to neighbourhood.cpp.
target_include_directories(fclass_lowlevel SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(fclass_lowlevel PRIVATE ${PCL_DEFINITIONS})
