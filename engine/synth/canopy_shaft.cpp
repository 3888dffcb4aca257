// Generator "canopy_shaft": a vertical shaft on a thicker handle carrying a domed canopy
// shell at its top.
#include <cmath>

#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double sl = p.number("shaft_length"), sr = p.number("shaft_radius");
  const double cr = p.number("canopy_radius"), ch = p.number("canopy_height");
  const double ct = p.number("canopy_thickness");
  const double hl = p.number("handle_length"), hr = p.number("handle_radius");
  if (!(sl > ch && sr > 0 && cr > 0 && ch > 0 && ct > 0 && hl > 0 && hr >= sr)) {
    throw InputError(
        "canopy_shaft: need shaft_length > canopy_height > 0, radii > 0, "
        "handle_radius >= shaft_radius");
  }
  TriangleMesh m;
  addTube(m, "handle", {{0, 0, 0}, {0, 0, hl}}, hr, 16);
  const double top = hl + sl;
  addTube(m, "shaft", {{0, 0, hl - 0.01}, {0, 0, top}}, sr, 12);
  // Domed shell: the lower surface from the apex down to the rim, then back up on top.
  std::vector<Eigen::Vector2d> profile;
  const int n = 12;
  const double apex = top - 0.5 * ct;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    profile.emplace_back(cr * s, apex - ch * std::pow(s, 1.6));
  }
  for (int i = n; i >= 0; --i) {
    const double s = static_cast<double>(i) / n;
    profile.emplace_back(cr * s, apex - ch * std::pow(s, 1.6) + ct);
  }
  addLathe(m, "canopy", profile, 48);
  return m;
}

}  // namespace

Generator canopyShaftGenerator() {
  Generator g;
  g.description = "a vertical shaft on a handle carrying a domed canopy shell at its top";
  g.params = {
      ParamSpec::number("shaft_length", 0.75, "m", "shaft length above the handle"),
      ParamSpec::number("shaft_radius", 0.007, "m", "shaft radius"),
      ParamSpec::number("canopy_radius", 0.45, "m", "radius of the canopy rim"),
      ParamSpec::number("canopy_height", 0.22, "m", "height of the dome from rim to apex"),
      ParamSpec::number("canopy_thickness", 0.006, "m", "thickness of the canopy shell"),
      ParamSpec::number("handle_length", 0.12, "m", "length of the handle at the bottom"),
      ParamSpec::number("handle_radius", 0.015, "m", "handle radius"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
