# Procedural objects from YAML recipes, non-valid variants, clutter and corpora of scans.
fclass_add_module(synth
  SOURCES distribution.cpp primitives.cpp generator.cpp recipe.cpp clutter.cpp manifest.cpp
          corpus.cpp legged_platform.cpp upholstered_block.cpp revolved_vessel.cpp
          revolved_dish.cpp winged_fuselage.cpp handled_roller.cpp canopy_shaft.cpp
          hook_frame.cpp strap_box.cpp
  PUBLIC_DEPS fclass::core fclass::scanner fclass::io yaml-cpp)
