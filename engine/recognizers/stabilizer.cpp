#include "engine/recognizers/stabilizer.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec stabilizerSpec() {
  ComponentSpec s;
  s.id = "stabilizer";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a small wing (vertical stability) or two similar small wings (horizontal)";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("area", Dimension::kArea, "visible area of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::distribution("span", Dimension::kLength, "span of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap to the attachment"),
  };
  s.realizations = {
      {"single_fin", "one small plate (vertical stabilizer)", {}},
      {"fin_pair",
       "two similar small plates sharing a normal (horizontal stabilizer)",
       {ParamSpec::number("max_size_ratio", 1.6, 1.0, 100.0,
                          "largest ratio of the larger to the smaller area"),
        ParamSpec::quantity("max_normal_angle", Dimension::kAngle, 0.2618,
                            "largest angle between the two normals")}},
  };
  s.cues_read = {cues::kAttachment, cues::kWingNormal};
  return s;
}

}  // namespace fclass
