# libFuzzer targets (FCLASS_FUZZ=ON with clang; see tools/fuzz.sh). The engine modules
# get -fsanitize=fuzzer-no-link,address,undefined through fclass_sanitizers.
if(NOT FCLASS_FUZZ)
  return()
endif()
add_executable(model_loader_fuzzer model_loader_fuzzer.cpp)
target_include_directories(model_loader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(model_loader_fuzzer PRIVATE fclass::model fclass::recognizers fclass_warnings)
target_compile_options(model_loader_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(model_loader_fuzzer PRIVATE -fsanitize=fuzzer)
