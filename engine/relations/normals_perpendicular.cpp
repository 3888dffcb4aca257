#include "engine/relations/normals_perpendicular.h"

namespace fclass {

ComponentSpec normalsPerpendicularSpec() {
  ComponentSpec s;
  s.id = "normals_perpendicular";
  s.kind = ComponentKind::kRelation;
  s.doc = "the surface normals of two plate parts are at right angles";
  s.params = {ParamSpec::number("relative_tolerance", 0.01, 0.0, 1.0,
                                "largest deviation from pi/2 as a fraction of pi/2 (the paper "
                                "uses 1%)")};
  s.roles = {{"a", "first plate part", false}, {"b", "second plate part", false}};
  return s;
}

}  // namespace fclass
