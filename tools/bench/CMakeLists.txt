# Benchmarks and data sweeps of the low level, built when FCLASS_BUILD_BENCHMARKS is on.
if(NOT FCLASS_BUILD_BENCHMARKS)
  return()
endif()
add_executable(fclass-lowlevel-sweep lowlevel_sweep.cpp)
target_link_libraries(fclass-lowlevel-sweep PRIVATE fclass::lowlevel fclass::io fclass::report
  fclass_warnings)

# Our stages against PCL's organized normals + plane segmentation and region growing.
add_executable(fclass-lowlevel-bench lowlevel_bench.cpp)
target_link_libraries(fclass-lowlevel-bench PRIVATE fclass::lowlevel fclass::parts fclass::io ${PCL_LIBRARIES}
  fclass_warnings)
target_include_directories(fclass-lowlevel-bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(fclass-lowlevel-bench PRIVATE ${PCL_DEFINITIONS})
add_executable(fclass-segbench segmentation_bench.cpp)
target_link_libraries(fclass-segbench PRIVATE fclass::parts fclass::report fclass::io fclass_warnings)
# The part kinds and containers against what each scan's category says they must be.
add_executable(fclass-kindbench kind_bench.cpp)
target_link_libraries(fclass-kindbench PRIVATE fclass::parts fclass::io fclass_warnings)
