#include "engine/relations/parallel.h"

namespace fclass {

ComponentSpec parallelSpec() {
  ComponentSpec s;
  s.id = "parallel";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts' directions are parallel (within a tolerance)";
  s.params = {ParamSpec::quantity("tolerance", Dimension::kAngle, 0.2618,
                                  "largest angle between the directions")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  return s;
}

}  // namespace fclass
