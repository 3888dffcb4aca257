#include "engine/recognizers/central_axis.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec centralAxisSpec() {
  ComponentSpec s;
  s.id = "central_axis";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a possibly deformed stick that the object's other parts are attached to";
  s.cost = 0.5;
  s.params = {
      ParamSpec::distribution("length", Dimension::kLength, "length along the axis",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("thickness", Dimension::kLength, "diameter across the axis",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("tilt", Dimension::kAngle,
                              "angle between the axis and up (90 deg = horizontal)",
                              Distribution::uniform(0.0, 1.5708, Dimension::kAngle)),
      ParamSpec::number("max_deformation", 0.2, 0.0, 1.0, "largest bending level allowed"),
  };
  s.realizations = {
      {"straight_stick", "one proper stick", {}},
      {"deformed_stick", "one bent stick (a fuselage, a curved shaft)", {}},
  };
  s.cues_written = {cues::kAttachment};
  return s;
}

}  // namespace fclass
