find_package(PNG REQUIRED)
fclass_add_module(report
  SOURCES image.cpp bitmap_font.cpp
  PUBLIC_DEPS fclass::core
  PRIVATE_DEPS PNG::PNG)
