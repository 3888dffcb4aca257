// Generator "revolved_dish": a shallow dish of revolution (a flat base rising to a rim).
#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double r = p.number("radius"), rb = p.number("base_radius"), h = p.number("height");
  const double t = p.number("thickness");
  if (!(r > rb && rb > t && h > t && t > 0)) {
    throw InputError(
        "revolved_dish: need radius > base_radius > thickness > 0, height > thickness");
  }
  TriangleMesh m;
  addLathe(m, "dish", {{0, 0}, {rb, 0}, {r, h - t}, {r, h}, {r - t, h}, {rb - 0.5 * t, t}, {0, t}},
           72);
  return m;
}

}  // namespace

Generator revolvedDishGenerator() {
  Generator g;
  g.description = "a shallow dish of revolution about z";
  g.params = {
      ParamSpec::number("radius", 0.12, "m", "outer radius of the rim"),
      ParamSpec::number("base_radius", 0.07, "m", "radius of the flat base"),
      ParamSpec::number("height", 0.02, "m", "overall height"),
      ParamSpec::number("thickness", 0.004, "m", "material thickness"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
