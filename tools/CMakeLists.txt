# Thin command-line front ends over the engine library. Each subcommand of `fclass`
# lives in fclass/cmd_<name>.cpp and is listed in fclass/commands.cpp.
add_library(fclass_cli_check STATIC fclass/model_check.cpp)
target_include_directories(fclass_cli_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fclass_cli_check PUBLIC fclass::model fclass::recognizers CLI11::CLI11
  PRIVATE fclass_warnings)

# What both programs below share: running a command line, the scanner commands' names.
add_library(fclass_cli_app STATIC fclass/run_app.cpp fclass/scanner_commands.cpp)
target_include_directories(fclass_cli_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fclass_cli_app PUBLIC fclass::core CLI11::CLI11 PRIVATE fclass_warnings)

# fclass links every module but the scanner and synth ones: Embree and Assimp would cost
# each command about 7 ms of start-up. Its `scan` and `synth` exec fclass-scanner.
add_executable(fclass fclass/main.cpp fclass/commands.cpp fclass/cmd_check.cpp)
target_link_libraries(fclass PRIVATE fclass::core fclass::model fclass::relations
  fclass::recognizers fclass::report fclass::io fclass::lowlevel fclass::parts fclass::search
  fclass_cli_check fclass_cli_app CLI11::CLI11 fclass_warnings)
target_sources(fclass PRIVATE fclass/cmd_segment.cpp)
target_sources(fclass PRIVATE fclass/cmd_hypotheses.cpp)
target_sources(fclass PRIVATE fclass/cmd_classify.cpp fclass/cmd_batch.cpp fclass/classify_pipeline.cpp fclass/verification_args.cpp)
target_sources(fclass PRIVATE fclass/cmd_batch_merge.cpp fclass/batch_outputs.cpp fclass/batch_shard.cpp
  fclass/batch_report_writer.cpp fclass/json_lines.cpp fclass/graphviz_svg.cpp)

add_executable(fclass-scanner fclass/scanner_main.cpp fclass/cmd_scan.cpp fclass/cmd_synth.cpp)
target_link_libraries(fclass-scanner PRIVATE fclass::scanner fclass::synth fclass::report
  fclass::io fclass_cli_app CLI11::CLI11 fclass_warnings)
target_compile_definitions(fclass-scanner PRIVATE FCLASS_RECIPES_DIR="${PROJECT_SOURCE_DIR}/tools/recipes")
# Built whenever fclass is: `fclass scan` needs it in the same directory.
add_dependencies(fclass fclass-scanner)

add_executable(fclass-check fclass/check_main.cpp)
target_link_libraries(fclass-check PRIVATE fclass_cli_check fclass_warnings)

install(TARGETS fclass fclass-scanner fclass-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_subdirectory(bench)
