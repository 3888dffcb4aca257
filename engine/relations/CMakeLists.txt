fclass_add_module(relations
  SOURCES
    above.cpp all_connected_to.cpp builtin_relations.cpp clear_above.cpp connected.cpp
    explains_object.cpp free_space.cpp level_sub_surface.cpp normals_perpendicular.cpp parallel.cpp part_geometry.cpp perpendicular.cpp
    relation.cpp room_for_sitter.cpp similar_size.cpp stability.cpp supports_stably.cpp
  PUBLIC_DEPS fclass::model fclass::parts)
