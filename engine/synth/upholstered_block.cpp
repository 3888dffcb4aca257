// Generator "upholstered_block": a blob-like seat (sofa, armchair) of rounded blocks: a
// base reaching the floor, a back block and optional arm blocks.
#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double w = p.number("width"), d = p.number("depth"), sh = p.number("seat_height");
  const double bh = p.number("back_height"), bt = p.number("back_thickness");
  const double ah = p.number("arm_height"), aw = p.number("arm_width");
  const double e = p.number("roundness");
  if (!(w > 2 * aw && d > bt && sh > 0 && e > 0 && e <= 1 && bt > 0)) {
    throw InputError(
        "upholstered_block: need width > 2 arm_width, depth > back_thickness, "
        "seat_height > 0, back_thickness > 0 and roundness in (0, 1]");
  }
  TriangleMesh m;
  const double inner_w = ah > 0 ? w - 2 * aw : w;
  addSuperellipsoid(m, "base", {0, -0.5 * bt, 0.5 * sh}, {0.5 * inner_w, 0.5 * (d - bt), 0.5 * sh},
                    e, 14, 24);
  const double top = sh + bh;
  addSuperellipsoid(m, "back", {0, 0.5 * d - 0.5 * bt, 0.5 * top}, {0.5 * w, 0.5 * bt, 0.5 * top},
                    e, 14, 24);
  if (ah > 0) {
    for (int side = 0; side < 2; ++side) {
      const double x = (side == 0 ? -1 : 1) * (0.5 * w - 0.5 * aw);
      addSuperellipsoid(m, side == 0 ? "arm_left" : "arm_right", {x, -0.5 * bt, 0.5 * (sh + ah)},
                        {0.5 * aw, 0.5 * (d - bt), 0.5 * (sh + ah)}, e, 14, 24);
    }
  }
  return m;
}

}  // namespace

Generator upholsteredBlockGenerator() {
  Generator g;
  g.description = "a blob-like seat of rounded blocks (base, back at +y, optional arms)";
  g.params = {
      ParamSpec::number("width", 0.85, "m", "overall size along x"),
      ParamSpec::number("depth", 0.85, "m", "overall size along y (the back is at +y)"),
      ParamSpec::number("seat_height", 0.42, "m", "height of the seat surface"),
      ParamSpec::number("back_height", 0.4, "m", "height of the back above the seat"),
      ParamSpec::number("back_thickness", 0.2, "m", "thickness of the back block"),
      ParamSpec::number("arm_height", 0.2, "m", "height of the arms above the seat (0: none)"),
      ParamSpec::number("arm_width", 0.15, "m", "width of an arm block"),
      ParamSpec::number("roundness", 0.3, "1", "superellipsoid exponent: 1 round, 0.1 boxy"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
