#include "engine/recognizers/support_to_ground.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec supportToGroundSpec() {
  ComponentSpec s;
  s.id = "support_to_ground";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "legs, one leg with a base, or a blob holding a part stably at a height";
  s.cost = 3.0;
  s.params = {
      ParamSpec::distribution("height", Dimension::kLength,
                              "height of the supported surface (or of the support's top) above "
                              "the support plane",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::quantity("ground_gap", Dimension::kLength, 0.03,
                          "largest height of a leg's lower end above the support plane"),
      ParamSpec::quantity("max_top_gap", Dimension::kLength, 0.05,
                          "largest gap between a leg's upper end and the supported surface"),
      ParamSpec::distribution("leg_thickness", Dimension::kLength, "diameter of each leg",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::quantity("max_leg_tilt", Dimension::kAngle, 0.5236,
                          "largest angle between a leg and up"),
      ParamSpec::number("min_support_fraction", 0.6, 0.0, 1.0,
                        "smallest fraction of the supported part's ground projection that "
                        "must lie inside the support polygon (second stability test)"),
  };
  s.realizations = {
      {"legs",
       "N separate legs whose contact polygon contains the supported part's centre",
       {ParamSpec::integer("count", 4, 1, 12, "number of legs")}},
      {"leg_with_base",
       "one central leg standing on a base (a star of sticks or a plate)",
       {ParamSpec::quantity("max_centre_offset", Dimension::kLength, 0.05,
                            "largest horizontal distance of the leg from the supported centre")}},
      {"blob",
       "a blob of plates under the supported part (a couch, a pedestal)",
       {ParamSpec::number("min_footprint_fraction", 0.5, 0.0, 1.0,
                          "smallest fraction of the supported part's ground projection covered "
                          "by the blob's footprint")}},
  };
  s.cues_read = {cues::kSupportedSurface};
  s.cues_written = {cues::kSupportTop};
  return s;
}

}  // namespace fclass
