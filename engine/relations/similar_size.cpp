#include "engine/relations/similar_size.h"

namespace fclass {

ComponentSpec similarSizeSpec() {
  ComponentSpec s;
  s.id = "similar_size";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts have similar area and largest extent";
  s.params = {ParamSpec::number("max_ratio", 1.6, 1.0, 100.0,
                                "largest ratio of the larger to the smaller measure")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  return s;
}

}  // namespace fclass
