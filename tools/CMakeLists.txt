# Thin command-line front ends over the engine library. Each subcommand of `fclass`
# lives in fclass/cmd_<name>.cpp and is listed in fclass/commands.cpp.
add_executable(fclass fclass/main.cpp fclass/commands.cpp fclass/cmd_check.cpp)
target_link_libraries(fclass PRIVATE fclass::engine CLI11::CLI11 fclass_warnings)
install(TARGETS fclass RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
