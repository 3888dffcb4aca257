#include "engine/recognizers/placeable.h"

#include "engine/recognizers/cue_ids.h"

namespace fclass {

ComponentSpec placeableSpec() {
  ComponentSpec s;
  s.id = "placeable";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a flat surface to place something on: one plate, or plates/sticks side by side";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("area", Dimension::kArea, "visible surface area of the part(s)",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::distribution("length", Dimension::kLength,
                              "longer side of the oriented bounding rectangle",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("width", Dimension::kLength,
                              "shorter side of the oriented bounding rectangle",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("height_above_ground", Dimension::kLength,
                              "height of the surface centre above the support plane",
                              Distribution::uniform(-1e3, 1e3, Dimension::kLength)),
      ParamSpec::distribution("tilt", Dimension::kAngle,
                              "angle between the surface normal and up (0 = horizontal surface, "
                              "90 deg = vertical surface such as a back support)",
                              Distribution::gaussian(0.0, 0.1745, Dimension::kAngle)),
      ParamSpec::number("max_deformation", 0.05, 0.0, 1.0,
                        "largest deformation level (rms distance to the plane / size) allowed"),
      ParamSpec::quantity("clearance_above", Dimension::kLength, 0.0,
                          "height above the surface that must be free of scan points (0: not "
                          "tested); unseen space counts as unknown, not free"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap to the attachment part given as a cue"),
  };
  s.realizations = {
      {"single_plate", "one plate, proper or deformed within max_deformation", {}},
      {"side_by_side",
       "several parallel plates or sticks side by side forming one surface",
       {ParamSpec::string("members", "any", {"plates", "sticks", "any"},
                          "which primitive parts may form the surface"),
        ParamSpec::integer("min_members", 2, 2, 64, "fewest plates/sticks in the group"),
        ParamSpec::quantity("max_gap", Dimension::kLength, 0.03,
                            "largest gap between neighbouring members"),
        ParamSpec::quantity("max_height_step", Dimension::kLength, 0.02,
                            "largest height difference between members' surfaces")}},
  };
  s.cues_read = {cues::kSupportTop, cues::kAttachment};
  s.cues_written = {cues::kSupportedSurface, cues::kAttachment};
  return s;
}

}  // namespace fclass
