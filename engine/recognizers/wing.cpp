#include "engine/recognizers/wing.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec wingSpec() {
  ComponentSpec s;
  s.id = "wing";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a plate attached to a central part";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("span", Dimension::kLength, "longer side of the plate",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("chord", Dimension::kLength, "shorter side of the plate",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("area", Dimension::kArea, "visible area",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::number("max_deformation", 0.1, 0.0, 1.0, "largest bending level allowed"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap to the attachment part"),
  };
  s.realizations = {{"single_plate", "one plate", {}}};
  s.cues_read = {cues::kAttachment};
  return s;
}

}  // namespace fclass
