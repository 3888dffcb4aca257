# Benchmarks and data sweeps of the low level, built when FCLASS_BUILD_BENCHMARKS is on.
if(NOT FCLASS_BUILD_BENCHMARKS)
  return()
endif()
add_executable(fclass-lowlevel-sweep lowlevel_sweep.cpp)
target_link_libraries(fclass-lowlevel-sweep PRIVATE fclass::lowlevel fclass::io fclass::report
  fclass_warnings)
