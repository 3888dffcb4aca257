#include "engine/recognizers/container.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec containerSpec() {
  ComponentSpec s;
  s.id = "container";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a concavity with an aperture that can hold contents";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("height", Dimension::kLength, "extent along the container axis",
                              Distribution::uniform(0.0, 10.0, Dimension::kLength)),
      ParamSpec::distribution("diameter", Dimension::kLength, "outer diameter (or width)",
                              Distribution::uniform(0.0, 10.0, Dimension::kLength)),
      ParamSpec::distribution("capacity", Dimension::kVolume, "estimated inner volume",
                              Distribution::uniform(0.0, 1e3, Dimension::kVolume)),
      ParamSpec::distribution("aperture_diameter", Dimension::kLength,
                              "diameter of the fitted aperture curve",
                              Distribution::uniform(0.0, 10.0, Dimension::kLength)),
      ParamSpec::distribution("aperture_tilt", Dimension::kAngle,
                              "angle between the aperture's outward normal and up (0 = opening "
                              "upward)",
                              Distribution::gaussian(0.0, 0.35, Dimension::kAngle)),
      ParamSpec::boolean("require_aperture", true,
                         "reject containers whose opening is not seen (a closed top)"),
  };
  s.realizations = {
      {"cylindrical_part", "one part fitted by a cylinder (or cone) with an open end", {}},
      {"convex_concave_pair",
       "a convex outer and a concave inner deformed plate in occlusion (paper 4.2)",
       {}},
  };
  s.cues_written = {cues::kAttachment};
  return s;
}

}  // namespace fclass
