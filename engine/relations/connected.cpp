#include "engine/relations/connected.h"

namespace fclass {

ComponentSpec connectedSpec() {
  ComponentSpec s;
  s.id = "connected";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts touch (connected adjacency, or occluded treated as touching unseen)";
  s.params = {
      ParamSpec::quantity("max_gap", Dimension::kLength, 0.02,
                          "largest distance between the parts' closest points"),
      ParamSpec::boolean("accept_occluded", true,
                         "an occluded adjacency is taken as the hypothesis that the parts touch"),
  };
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  return s;
}

}  // namespace fclass
