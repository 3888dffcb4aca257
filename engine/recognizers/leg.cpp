#include "engine/recognizers/leg.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec legSpec() {
  ComponentSpec s;
  s.id = "leg";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a stick or joined sticks from the ground up to the part it holds";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("length", Dimension::kLength, "length along the (bent) stick axis",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("thickness", Dimension::kLength, "stick diameter",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::distribution("tilt", Dimension::kAngle, "angle between the stick and up",
                              Distribution::gaussian(0.0, 0.35, Dimension::kAngle)),
      ParamSpec::quantity("ground_gap", Dimension::kLength, 0.03,
                          "largest height of the lower end above the support plane"),
  };
  s.realizations = {
      {"single_stick", "one stick", {}},
      {"joined_sticks",
       "several sticks connected end to end",
       {ParamSpec::integer("max_members", 3, 2, 8, "most sticks in one leg"),
        ParamSpec::quantity("max_joint_gap", Dimension::kLength, 0.02,
                            "largest gap between joined stick ends")}},
  };
  s.cues_read = {cues::kSupportedSurface};
  return s;
}

}  // namespace fclass
