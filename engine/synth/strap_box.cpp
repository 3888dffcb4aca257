// Generator "strap_box": a rounded box body with one or two loop handles above its top.
#include <cmath>

#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double w = p.number("width"), d = p.number("depth"), h = p.number("height");
  const double e = p.number("roundness");
  const int handles = p.count("handle_count");
  const double hh = p.number("handle_height"), span = p.number("handle_span");
  const double hr = p.number("handle_radius");
  if (!(w > 0 && d > 0 && h > 0 && e > 0 && e <= 1 && handles >= 0 && handles <= 2 && span < w &&
        hr > 0 && hh > hr)) {
    throw InputError(
        "strap_box: need positive sizes, roundness in (0, 1], handle_count 0-2, "
        "handle_span < width, handle_height > handle_radius > 0");
  }
  TriangleMesh m;
  addSuperellipsoid(m, "body", {0, 0, 0.5 * h}, {0.5 * w, 0.5 * d, 0.5 * h}, e, 16, 24);
  for (int k = 0; k < handles; ++k) {
    const double y = handles == 1 ? 0.0 : (k == 0 ? -0.3 : 0.3) * d;
    std::vector<Eigen::Vector3d> path;
    const int n = 24;
    const double base = h - 0.02;  // the straps start inside the body
    for (int i = 0; i <= n; ++i) {
      const double a = M_PI * i / n;
      path.emplace_back(0.5 * span * std::cos(a), y, base + (hh + 0.02) * std::sin(a));
    }
    addTube(m, "handle_" + std::to_string(k), path, hr, 10);
  }
  return m;
}

}  // namespace

Generator strapBoxGenerator() {
  Generator g;
  g.description = "a rounded box body with one or two loop handles above its top";
  g.params = {
      ParamSpec::number("width", 0.34, "m", "body size along x"),
      ParamSpec::number("depth", 0.13, "m", "body size along y"),
      ParamSpec::number("height", 0.27, "m", "body height"),
      ParamSpec::number("roundness", 0.25, "1", "superellipsoid exponent of the body"),
      ParamSpec::number("handle_count", 2, "count", "number of loop handles (0-2)"),
      ParamSpec::number("handle_height", 0.12, "m", "height of the loops above the top"),
      ParamSpec::number("handle_span", 0.14, "m", "distance between a loop's two ends"),
      ParamSpec::number("handle_radius", 0.008, "m", "radius of the loop's cross-section"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
