#include "engine/relations/perpendicular.h"

namespace fclass {

ComponentSpec perpendicularSpec() {
  ComponentSpec s;
  s.id = "perpendicular";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts' directions are at right angles (within a tolerance)";
  s.params = {
      ParamSpec::quantity("tolerance", Dimension::kAngle, 0.3491, "largest deviation from 90 deg")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  return s;
}

}  // namespace fclass
