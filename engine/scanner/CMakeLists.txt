# The virtual range scanner. Embree and Assimp stay inside ray_caster.cpp and
# mesh_loader.cpp.
fclass_add_module(scanner
  SOURCES rng.cpp triangle_mesh.cpp mesh_check.cpp mesh_loader.cpp ray_caster.cpp
          sensor_model.cpp camera_pose.cpp range_scanner.cpp
  PUBLIC_DEPS fclass::core
  PRIVATE_DEPS embree assimp::assimp)
