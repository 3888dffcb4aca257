fclass_add_module(search
  SOURCES
    class_index.cpp class_result.cpp class_verifier.cpp classifier.cpp knowledge_repository.cpp
    probability.cpp search_options.cpp utility.cpp
  PUBLIC_DEPS fclass::model fclass::recognizers fclass::relations fclass::parts)
