#include "engine/recognizers/off_ground_support.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec offGroundSupportSpec() {
  ComponentSpec s;
  s.id = "off_ground_support";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "two wings of the same size and surface that share a normal";
  s.cost = 2.0;
  s.params = {
      ParamSpec::distribution("wing_area", Dimension::kArea, "visible area of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::distribution("wing_span", Dimension::kLength, "span of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::number("max_size_ratio", 1.6, 1.0, 100.0,
                        "largest ratio of the larger to the smaller wing area"),
      ParamSpec::quantity("max_normal_angle", Dimension::kAngle, 0.2618,
                          "largest angle between the two wings' normals"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap between each wing and the attachment"),
  };
  s.realizations = {{"wing_pair", "two plates on opposite sides of the attachment", {}}};
  s.cues_read = {cues::kAttachment};
  s.cues_written = {cues::kWingNormal, cues::kAttachment};
  return s;
}

}  // namespace fclass
