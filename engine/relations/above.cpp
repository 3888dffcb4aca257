#include "engine/relations/above.h"

namespace fclass {

ComponentSpec aboveSpec() {
  ComponentSpec s;
  s.id = "above";
  s.kind = ComponentKind::kRelation;
  s.doc = "the upper part's centre is higher than the lower part's";
  s.params = {ParamSpec::quantity("min_height_difference", Dimension::kLength, 0.0,
                                  "smallest height difference of the centres")};
  s.roles = {{"upper", "the higher part", false}, {"lower", "the lower part", false}};
  return s;
}

}  // namespace fclass
