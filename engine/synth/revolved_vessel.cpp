// Generator "revolved_vessel": an open container of revolution (cylindrical, tapered or
// bulging wall), optionally on a stem and foot, optionally with a loop handle on the +x
// side. Non-valid variants: the handle's opening filled by a plate ("blocker"), the
// aperture closed by a lid.
#include <cmath>

#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double h = p.number("height"), rb = p.number("radius");
  const double rt = rb * p.number("top_ratio");
  const double bulge = p.number("bulge"), wall = p.number("wall"), bottom = p.number("bottom");
  const double stem = p.number("stem_height");
  if (!(h > 0 && rb > wall && rt > wall && wall > 0 && bottom > 0 && bottom < h &&
        rb + bulge > wall && stem >= 0)) {
    throw InputError("revolved_vessel: need height > bottom > 0, radii > wall > 0, stem >= 0");
  }
  TriangleMesh m;
  const double z0 = stem > 0 ? p.number("foot_thickness") + stem : 0.0;
  auto outer = [&](double z) { return rb + (rt - rb) * z / h + bulge * std::sin(M_PI * z / h); };
  const int steps = 16;
  std::vector<Eigen::Vector2d> profile{{0, z0}};
  for (int i = 0; i <= steps; ++i) {
    const double z = h * i / steps;
    profile.emplace_back(outer(z), z0 + z);
  }
  for (int i = steps; i >= 0; --i) {
    const double z = bottom + (h - bottom) * i / steps;
    profile.emplace_back(outer(z) - wall, z0 + z);
  }
  profile.emplace_back(0, z0 + bottom);
  addLathe(m, "body", profile, 64);

  if (stem > 0) {
    const double ft = p.number("foot_thickness"), fr = p.number("foot_radius");
    addLathe(m, "foot", {{0, 0}, {fr, 0}, {fr, ft}, {0, ft}}, 48);
    addTube(m, "stem", {{0, 0, ft - 0.001}, {0, 0, z0 + 0.002}}, p.number("stem_radius"), 16);
  }
  if (p.flag("lid")) {
    const double r = outer(h);
    addLathe(m, "lid", {{0, z0 + h}, {r, z0 + h}, {r, z0 + h + wall}, {0, z0 + h + wall}}, 64);
  }
  if (p.flag("handle")) {
    const double zc = z0 + p.number("handle_center") * h;
    const double half_span = 0.5 * p.number("handle_span");
    const double reach = p.number("handle_reach"), ht = p.number("handle_thickness");
    if (zc - half_span < z0 || zc + half_span > z0 + h || !(reach > ht) || !(ht > 0)) {
      throw InputError(
          "revolved_vessel: the handle must attach within the body height and "
          "reach further than its thickness");
    }
    std::vector<Eigen::Vector3d> path;
    const int n = 24;
    for (int i = 0; i <= n; ++i) {
      const double a = -M_PI / 2 + M_PI * i / n;
      const double z = zc + half_span * std::sin(a);
      path.emplace_back(outer(z - z0) - 0.5 * wall + reach * std::cos(a), 0.0, z);
    }
    addTube(m, "handle", path, ht, 12);
    if (p.flag("handle_blocked")) {
      const double x0 = outer(zc - z0) - 0.5 * wall;
      const double x1 = x0 + reach - 0.5 * ht;
      addBox(m, "blocker", {0.5 * (x0 + x1), 0, zc}, {0.5 * (x1 - x0), 0.6 * ht, 0.85 * half_span});
    }
  }
  return m;
}

}  // namespace

Generator revolvedVesselGenerator() {
  Generator g;
  g.description =
      "an open container of revolution about z, optionally on a stem, optionally with a loop "
      "handle on the +x side";
  g.params = {
      ParamSpec::number("height", 0.1, "m", "height of the container"),
      ParamSpec::number("radius", 0.04, "m", "outer radius at the bottom"),
      ParamSpec::number("top_ratio", 1.0, "1", "outer radius at the rim / radius (1: cylinder)"),
      ParamSpec::number("bulge", 0.0, "m", "extra radius at mid-height (negative: waist)"),
      ParamSpec::number("wall", 0.004, "m", "wall thickness"),
      ParamSpec::number("bottom", 0.008, "m", "thickness of the bottom"),
      ParamSpec::number("stem_height", 0.0, "m", "length of a stem under the container (0: none)"),
      ParamSpec::number("stem_radius", 0.005, "m", "stem radius"),
      ParamSpec::number("foot_radius", 0.035, "m", "radius of the foot disc under a stem"),
      ParamSpec::number("foot_thickness", 0.005, "m", "thickness of that foot"),
      ParamSpec::flag("handle", false, "add a loop handle on the +x side"),
      ParamSpec::number("handle_center", 0.55, "1", "height of the handle centre / height"),
      ParamSpec::number("handle_span", 0.06, "m", "vertical distance of the two attachments"),
      ParamSpec::number("handle_reach", 0.03, "m", "how far the handle stands off the wall"),
      ParamSpec::number("handle_thickness", 0.006, "m", "radius of the handle's cross-section"),
      ParamSpec::flag("handle_blocked", false, "fill the handle's opening with a slab"),
      ParamSpec::flag("lid", false, "close the aperture with a lid"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
