#include "engine/relations/clear_above.h"

namespace fclass {

ComponentSpec clearAboveSpec() {
  ComponentSpec s;
  s.id = "clear_above";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "no scan points stand on the surface within the given height";
  s.params = {
      ParamSpec::quantity("height", Dimension::kLength, 0.2, "height above the surface tested"),
      ParamSpec::number("max_occupied_fraction", 0.02, 0.0, 1.0,
                        "largest fraction of samples over the surface holding scan points"),
  };
  s.roles = {{"surface", "the placeable surface", false}};
  return s;
}

}  // namespace fclass
