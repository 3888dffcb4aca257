fclass_add_module(io
  SOURCES
    scan_reader.cpp
    manifest_reader.cpp
    pcd_reader.cpp
    ply_reader.cpp
    xyz_reader.cpp
    pcd_writer.cpp
  PUBLIC_DEPS fclass::core Eigen3::Eigen
  PRIVATE_DEPS ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
# PCL stays private: its headers are only included by .cpp files.
target_include_directories(fclass_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(fclass_io PRIVATE ${PCL_DEFINITIONS})
