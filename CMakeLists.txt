# fclass: function-based classification of objects in raw range images.
cmake_minimum_required(VERSION 3.25)
# PCL's config pulls in VTK, whose config needs the C language (MPI::MPI_C).
project(fclass VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FCLASS_BUILD_TESTS "Build the Catch2 test suites" ON)
option(FCLASS_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(FCLASS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FCLASS_FUZZ "Build libFuzzer targets (needs clang and libclang-rt-14-dev)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(FclassModule)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# PCL stays inside a few .cpp files of lowlevel/ (its k-d tree): its headers are slow to
# compile. Its io, features and segmentation serve the tests and the benchmarks only.
set(FCLASS_PCL_COMPONENTS common io kdtree search features filters sample_consensus segmentation)
find_package(PCL 1.13 REQUIRED COMPONENTS ${FCLASS_PCL_COMPONENTS})
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
set(FCLASS_NEEDS_PCL 1)
set(FCLASS_NEEDS_EMBREE 1)
set(FCLASS_NEEDS_ASSIMP 1)
string(REPLACE ";" " " FCLASS_PCL_COMPONENTS "${FCLASS_PCL_COMPONENTS}")

add_subdirectory(engine)
add_subdirectory(tools)
add_subdirectory(tests/fuzz)  # libFuzzer targets when FCLASS_FUZZ=ON

if(FCLASS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fclassConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fclassConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fclass)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fclassConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT fclassTargets NAMESPACE fclass:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fclass)
install(FILES ${PROJECT_BINARY_DIR}/fclassConfig.cmake ${PROJECT_BINARY_DIR}/fclassConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fclass)
install(DIRECTORY classes.d design_patterns schemas DESTINATION ${CMAKE_INSTALL_DATADIR}/fclass)
