// Generator "handled_roller": a cylinder lying along x with a thinner coaxial handle at
// each end.
#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double bl = p.number("body_length"), br = p.number("body_radius");
  const double hl = p.number("handle_length"), hr = p.number("handle_radius");
  if (!(bl > 0 && br > hr && hr > 0 && hl > 0)) {
    throw InputError(
        "handled_roller: need body_length, handle_length > 0 and "
        "body_radius > handle_radius > 0");
  }
  TriangleMesh m;
  addTube(m, "body", {{-0.5 * bl, 0, br}, {0.5 * bl, 0, br}}, br, 32);
  const double inside = 0.01;  // the handles reach into the body
  addTube(m, "handle_left", {{-0.5 * bl + inside, 0, br}, {-0.5 * bl - hl, 0, br}}, hr, 16);
  addTube(m, "handle_right", {{0.5 * bl - inside, 0, br}, {0.5 * bl + hl, 0, br}}, hr, 16);
  return m;
}

}  // namespace

Generator handledRollerGenerator() {
  Generator g;
  g.description = "a cylinder lying along x with a thinner coaxial handle at each end";
  g.params = {
      ParamSpec::number("body_length", 0.3, "m", "length of the thick middle cylinder"),
      ParamSpec::number("body_radius", 0.03, "m", "its radius"),
      ParamSpec::number("handle_length", 0.09, "m", "length of each handle"),
      ParamSpec::number("handle_radius", 0.012, "m", "handle radius"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
