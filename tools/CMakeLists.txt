# Thin command-line front ends over the engine library. Each subcommand of `fclass`
# lives in fclass/cmd_<name>.cpp and is listed in fclass/commands.cpp.
add_library(fclass_cli_check STATIC fclass/model_check.cpp)
target_include_directories(fclass_cli_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fclass_cli_check PUBLIC fclass::model fclass::recognizers CLI11::CLI11
  PRIVATE fclass_warnings)

add_executable(fclass fclass/main.cpp fclass/commands.cpp fclass/cmd_check.cpp)
target_link_libraries(fclass PRIVATE fclass::engine fclass_cli_check CLI11::CLI11 fclass_warnings)
target_sources(fclass PRIVATE fclass/cmd_scan.cpp fclass/cmd_synth.cpp)
target_sources(fclass PRIVATE fclass/cmd_segment.cpp)
target_sources(fclass PRIVATE fclass/cmd_hypotheses.cpp)
target_sources(fclass PRIVATE fclass/cmd_classify.cpp fclass/cmd_batch.cpp fclass/classify_pipeline.cpp fclass/verification_args.cpp)
target_compile_definitions(fclass PRIVATE FCLASS_RECIPES_DIR="${PROJECT_SOURCE_DIR}/tools/recipes")

add_executable(fclass-check fclass/check_main.cpp)
target_link_libraries(fclass-check PRIVATE fclass_cli_check fclass_warnings)

install(TARGETS fclass fclass-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_subdirectory(bench)
