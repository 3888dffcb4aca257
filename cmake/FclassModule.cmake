# Helpers shared by every engine module, tool and test target.

# Warnings as errors for the project's own code only (third-party headers come in as SYSTEM).
add_library(fclass_warnings INTERFACE)
target_compile_options(fclass_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> $<$<CXX_COMPILER_ID:Clang>:-Wshadow-uncaptured-local>
  -Wno-error=deprecated-declarations
  # GCC 12 reports false maybe-uninitialized positives inside libstdc++ at -O2/-O3
  # (GCC bugs 105562, 107138); the sanitizer build catches real uninitialized reads.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(FCLASS_FUZZ)
  # The clang fuzz build hunts crashes; the GCC build is the warnings gate (clang's
  # -Wpedantic also flags GNU extensions such as anonymous structs elsewhere in the engine).
  target_compile_options(fclass_warnings INTERFACE -Wno-error)
endif()
install(TARGETS fclass_warnings EXPORT fclassTargets)

add_library(fclass_sanitizers INTERFACE)
if(FCLASS_SANITIZE)
  target_compile_options(fclass_sanitizers INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(fclass_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
if(FCLASS_FUZZ)
  # Coverage for libFuzzer plus ASan/UBSan in every module; the fuzz targets themselves
  # add -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
  target_compile_options(fclass_sanitizers INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(fclass_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS fclass_sanitizers EXPORT fclassTargets)

# fclass_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates the static library fclass_<name> with the alias fclass::<name>, exported for
# find_package(fclass). Headers are included as "engine/<name>/<file>.h".
function(fclass_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fclass_${name} STATIC ${M_SOURCES})
  add_library(fclass::${name} ALIAS fclass_${name})
  set_target_properties(fclass_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(fclass_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fclass>)
  target_link_libraries(fclass_${name} PUBLIC ${M_PUBLIC_DEPS} fclass_sanitizers
    PRIVATE ${M_PRIVATE_DEPS} $<BUILD_INTERFACE:fclass_warnings>)
  install(TARGETS fclass_${name} EXPORT fclassTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fclass/engine/${name}
    FILES_MATCHING PATTERN "*.h")
endfunction()

# fclass_add_test_suite(<name> SOURCES ... DEPS ...): a Catch2 v2 executable whose test
# cases ctest discovers one by one. Tests run from the source tree so that they can
# reach tests/data and ../shared/data by relative path. `--warn NoTests` fails a ctest
# entry whose name matches no test case (a ';' in a name splits it into two such
# entries, which would otherwise pass without running anything).
function(fclass_add_test_suite name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${name} ${T_SOURCES})
  target_link_libraries(test_${name} PRIVATE fclass_catch_main ${T_DEPS} fclass_warnings)
  target_compile_definitions(test_${name} PRIVATE
    FCLASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FCLASS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    TEST_PREFIX "${name}: " DISCOVERY_TIMEOUT 60 EXTRA_ARGS --warn NoTests)
endfunction()
