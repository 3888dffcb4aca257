#include "engine/relations/all_connected_to.h"

namespace fclass {

ComponentSpec allConnectedToSpec() {
  ComponentSpec s;
  s.id = "all_connected_to";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "every other found part is connected to the hub part";
  s.params = {
      ParamSpec::quantity("max_gap", Dimension::kLength, 0.03,
                          "largest distance between a part and the hub"),
      ParamSpec::boolean("accept_occluded", true, "an occluded adjacency counts as connected"),
  };
  s.roles = {{"hub", "the part all others attach to", false}};
  return s;
}

}  // namespace fclass
