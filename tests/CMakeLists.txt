find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(fclass_catch_main STATIC catch_main.cpp)
target_link_libraries(fclass_catch_main PUBLIC Catch2::Catch2)

# One suite per engine module, mirroring engine/ (tests/<module>/<file>.cpp).
fclass_add_test_suite(core SOURCES core/error.cpp core/registry.cpp core/units.cpp DEPS fclass::core)
fclass_add_test_suite(model
  SOURCES model/distribution.cpp model/model_library.cpp model/schema_generator.cpp model/broken_corpus.cpp
  DEPS fclass::model fclass::recognizers)
fclass_add_test_suite(recognizers SOURCES recognizers/no_class_names.cpp recognizers/recognizer.cpp recognizers/support_to_ground.cpp recognizers/placeable.cpp recognizers/leg.cpp recognizers/handle.cpp recognizers/container.cpp recognizers/central_axis.cpp recognizers/wing.cpp recognizers/off_ground_support.cpp recognizers/stabilizer.cpp DEPS fclass::recognizers)
fclass_add_test_suite(relations SOURCES relations/part_geometry.cpp relations/stability.cpp relations/connected.cpp relations/perpendicular.cpp relations/supports_stably.cpp relations/room_for_sitter.cpp relations/all_connected_to.cpp DEPS fclass::relations)
fclass_add_test_suite(report SOURCES report/image.cpp report/bitmap_font.cpp report/depth_image.cpp report/contact_sheet.cpp DEPS fclass::report PNG::PNG)
fclass_add_test_suite(io SOURCES io/scan_reader.cpp io/pcd_reader.cpp io/ply_reader.cpp io/xyz_reader.cpp DEPS fclass::io ${PCL_LIBRARIES})
target_include_directories(test_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
fclass_add_test_suite(parts SOURCES parts/part_fitting.cpp parts/quadric_fit.cpp parts/space_oracle.cpp parts/region_merging.cpp parts/part_relations.cpp parts/blobs.cpp parts/containers.cpp parts/segment_scan.cpp parts/segmentation_score.cpp parts/real_scans.cpp DEPS fclass::parts)
fclass_add_test_suite(scanner SOURCES scanner/rng.cpp scanner/triangle_mesh.cpp scanner/mesh_check.cpp scanner/mesh_loader.cpp scanner/ray_caster.cpp scanner/sensor_model.cpp scanner/camera_pose.cpp scanner/range_scanner.cpp DEPS fclass::scanner)
fclass_add_test_suite(io_writer SOURCES io/pcd_writer.cpp DEPS fclass::io ${PCL_LIBRARIES})
target_include_directories(test_io_writer SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
add_test(NAME "model: bundled YAML validates against the JSON Schemas" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/model/validate_schemas.py ${PROJECT_SOURCE_DIR})
fclass_add_test_suite(cli_check SOURCES cli/fclass_check.cpp DEPS fclass::core)
add_dependencies(test_cli_check fclass-check fclass)
add_test(NAME "install: a find_package(fclass) consumer builds and runs" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
fclass_add_test_suite(lowlevel SOURCES lowlevel/support_plane.cpp lowlevel/object_isolation.cpp lowlevel/object_frame.cpp lowlevel/normals.cpp lowlevel/region_growing.cpp lowlevel/region_graph.cpp lowlevel/low_level.cpp DEPS fclass::lowlevel fclass::io)
fclass_add_test_suite(synth SOURCES synth/distribution.cpp synth/primitives.cpp synth/generator.cpp synth/recipe.cpp synth/clutter.cpp synth/manifest.cpp synth/corpus.cpp DEPS fclass::synth ${PCL_LIBRARIES})
target_include_directories(test_synth SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
fclass_add_test_suite(cli_scan SOURCES cli/scan.cpp cli/synth.cpp DEPS fclass::core)
add_dependencies(test_cli_scan fclass)
