fclass_add_module(model
  SOURCES
    bundled_paths.cpp
    component_spec.cpp
    distribution.cpp
    model_library.cpp
    param_reader.cpp
    parameter.cpp
    schema_generator.cpp
    text_guard.cpp
    yaml_document.cpp
    yaml_reader.cpp
    yaml_syntax_error.cpp
  PUBLIC_DEPS fclass::core yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(fclass_model PRIVATE
  FCLASS_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}"
  FCLASS_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/fclass")
