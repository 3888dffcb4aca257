fclass_add_module(recognizers
  SOURCES
    builtin_catalog.cpp central_axis.cpp container.cpp handle.cpp hypothesis_builder.cpp leg.cpp
    off_ground_support.cpp placeable.cpp recognizer.cpp stabilizer.cpp support_to_ground.cpp
    wing.cpp
  PUBLIC_DEPS fclass::model fclass::relations fclass::parts)
