find_package(PNG REQUIRED)
fclass_add_module(report
  SOURCES image.cpp bitmap_font.cpp depth_image.cpp contact_sheet.cpp
  PUBLIC_DEPS fclass::core
  PRIVATE_DEPS PNG::PNG)
target_sources(fclass_report PRIVATE part_colors.cpp segmentation_json.cpp segmentation_ply.cpp segmentation_png.cpp segmentation_table.cpp)
target_link_libraries(fclass_report PUBLIC fclass::parts nlohmann_json::nlohmann_json)
target_sources(fclass_report PRIVATE classification_json.cpp classification_table.cpp)
target_link_libraries(fclass_report PUBLIC fclass::search)
target_sources(fclass_report PRIVATE batch_summary.cpp run_comparison.cpp html_text.cpp
  scan_page_names.cpp batch_report_html.cpp trace_tree_text.cpp recognizer_work_table.cpp)
