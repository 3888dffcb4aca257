#include "engine/recognizers/handle.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec handleSpec() {
  ComponentSpec s;
  s.id = "handle";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a graspable part attached on one or two sides to the object";
  s.cost = 1.5;
  s.params = {
      ParamSpec::distribution("grasp_length", Dimension::kLength,
                              "length of the graspable span (along the handle)",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::distribution("grasp_thickness", Dimension::kLength,
                              "thickness of the handle where it is held",
                              Distribution::uniform(0.0, 0.2, Dimension::kLength)),
      ParamSpec::distribution("offset", Dimension::kLength,
                              "largest distance of the handle from the attachment's surface",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::quantity("finger_clearance", Dimension::kLength, 0.015,
                          "free space needed between handle and attachment for fingers; scan "
                          "points there make it ungraspable, unseen space is unknown"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.02,
                          "largest gap between a handle end and the attachment"),
  };
  s.realizations = {
      {"two_sided", "a loop connected to the attachment at both ends", {}},
      {"one_sided", "a bar connected to the attachment at one end", {}},
  };
  s.cues_read = {cues::kAttachment};
  return s;
}

}  // namespace fclass
