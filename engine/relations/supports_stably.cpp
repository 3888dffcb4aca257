#include "engine/relations/supports_stably.h"

namespace fclass {

ComponentSpec supportsStablySpec() {
  ComponentSpec s;
  s.id = "supports_stably";
  s.kind = ComponentKind::kRelation;
  s.doc = "the support holds the supported part with its centre over the support polygon";
  s.params = {
      ParamSpec::number("min_support_fraction", 0.6, 0.0, 1.0,
                        "smallest fraction of the supported part's ground projection inside "
                        "the support polygon"),
      ParamSpec::quantity("max_gap", Dimension::kLength, 0.05,
                          "largest gap between the support's top and the supported part"),
  };
  s.roles = {{"support", "the part that holds", false}, {"supported", "the part held up", false}};
  return s;
}

}  // namespace fclass
