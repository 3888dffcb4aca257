# A project outside fclass that uses an installed fclass through find_package, as a
# downstream user would. Built by tests/install/install_test.sh against a temporary
# install prefix (CMAKE_PREFIX_PATH); it compiles only main.cpp.
cmake_minimum_required(VERSION 3.25)
# fclass's dependencies (PCL -> VTK) need the C language enabled, as in fclass itself.
project(fclass_install_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fclass REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fclass::engine)
