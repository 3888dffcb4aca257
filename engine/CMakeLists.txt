# One static library per module, dependencies one way (DESIGN.md):
# core <- model <- recognizers/relations; core <- io <- lowlevel <- parts; ...
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(relations)
add_subdirectory(recognizers)
add_subdirectory(io)
add_subdirectory(lowlevel)
add_subdirectory(report)
add_subdirectory(parts)
add_subdirectory(scanner)

# fclass::engine: everything, for consumers of find_package(fclass).
add_library(fclass_engine INTERFACE)
add_library(fclass::engine ALIAS fclass_engine)
set_target_properties(fclass_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(fclass_engine INTERFACE fclass_core fclass_model fclass_relations fclass_recognizers)
target_link_libraries(fclass_engine INTERFACE fclass_report)
target_link_libraries(fclass_engine INTERFACE fclass_io)
target_link_libraries(fclass_engine INTERFACE fclass_lowlevel)
target_link_libraries(fclass_engine INTERFACE fclass_scanner)
target_link_libraries(fclass_engine INTERFACE fclass_parts)
install(TARGETS fclass_engine EXPORT fclassTargets)
