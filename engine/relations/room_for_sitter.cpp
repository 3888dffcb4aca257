#include "engine/relations/room_for_sitter.h"

namespace fclass {

ComponentSpec roomForSitterSpec() {
  ComponentSpec s;
  s.id = "room_for_sitter";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "the seat, its back and its support leave room for a sitter's body and legs";
  s.params = {
      ParamSpec::quantity("body_clearance", Dimension::kLength, 0.3,
                          "free height needed above the seat, in front of the back"),
      ParamSpec::quantity("leg_room", Dimension::kLength, 0.25,
                          "free depth needed below the seat's front edge for the legs"),
      ParamSpec::number("max_occupied_fraction", 0.02, 0.0, 1.0,
                        "largest fraction of the tested volume's samples holding scan points"),
  };
  s.roles = {{"seat", "the sitting surface", false},
             {"back", "the back support", true},
             {"support", "the support to ground", true}};
  return s;
}

}  // namespace fclass
