// Generator "winged_fuselage": an elongated body along x (nose at +x) with two wings,
// a horizontal and a vertical stabilizer at the tail; either stabilizer can be left out.
#include <cmath>

#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double len = p.number("length"), r = p.number("fuselage_radius");
  const double span = p.number("wingspan"), chord = p.number("wing_chord");
  const double wt = p.number("wing_thickness");
  if (!(len > 4 * r && r > 0 && span > 2 * r && chord > 0 && wt > 0 && chord < len)) {
    throw InputError(
        "winged_fuselage: need length > 4 fuselage_radius, wingspan > 2 "
        "fuselage_radius, wing_chord in (0, length), wing_thickness > 0");
  }
  TriangleMesh m;
  addSuperellipsoid(m, "fuselage", {0, 0, r}, {0.5 * len, r, r}, 1.0, 16, 24);
  const double x_wing = 0.5 * len - p.number("wing_position") * len;
  const double z_wing = r + p.number("wing_offset") * r;
  const double sweep = p.number("wing_sweep_deg") * M_PI / 180.0;
  const double half = 0.5 * span;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // left wing at +y
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(-s * sweep, Eigen::Vector3d::UnitZ()).matrix();
    const double reach = half - 0.5 * r;  // from inside the fuselage to the tip
    const Eigen::Vector3d root(x_wing, s * 0.5 * r, z_wing);
    addBox(m, side == 0 ? "wing_left" : "wing_right",
           root + rot * Eigen::Vector3d(0, s * 0.5 * reach, 0),
           {0.5 * chord, 0.5 * reach, 0.5 * wt}, rot);
  }
  const double x_tail = -0.5 * len + 0.6 * p.number("stabilizer_chord");
  const double sc = p.number("stabilizer_chord");
  if (p.flag("horizontal_stabilizer")) {
    // Two small wings, one each side of the tail (the paper's "set of two plates").
    const double hs = 0.5 * p.number("stabilizer_span") - 0.5 * r;
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;
      addBox(m, side == 0 ? "stabilizer_h_left" : "stabilizer_h_right",
             {x_tail, s * (0.5 * r + 0.5 * hs), r + 0.3 * r}, {0.5 * sc, 0.5 * hs, 0.4 * wt});
    }
  }
  if (p.flag("vertical_stabilizer")) {
    const double vh = p.number("fin_height");
    addBox(m, "stabilizer_v", {x_tail, 0, r + 0.3 * r + 0.5 * vh}, {0.5 * sc, 0.4 * wt, 0.5 * vh});
  }
  return m;
}

}  // namespace

Generator wingedFuselageGenerator() {
  Generator g;
  g.description =
      "an elongated body along x with two wings and tail stabilizers, lying on its belly";
  g.params = {
      ParamSpec::number("length", 0.4, "m", "fuselage length"),
      ParamSpec::number("fuselage_radius", 0.03, "m", "fuselage radius"),
      ParamSpec::number("wingspan", 0.4, "m", "tip-to-tip span of the wings"),
      ParamSpec::number("wing_chord", 0.07, "m", "wing chord"),
      ParamSpec::number("wing_thickness", 0.008, "m", "wing thickness"),
      ParamSpec::number("wing_position", 0.4, "1", "distance of the wings from the nose / length"),
      ParamSpec::number("wing_offset", -0.3, "1", "wing height relative to the axis / radius"),
      ParamSpec::number("wing_sweep_deg", 10.0, "deg", "backward sweep of the wings"),
      ParamSpec::number("stabilizer_chord", 0.045, "m", "chord of the tail surfaces"),
      ParamSpec::number("stabilizer_span", 0.15, "m", "span of the horizontal stabilizer"),
      ParamSpec::number("fin_height", 0.07, "m", "height of the vertical stabilizer"),
      ParamSpec::flag("horizontal_stabilizer", true, "add the horizontal stabilizer"),
      ParamSpec::flag("vertical_stabilizer", true, "add the vertical stabilizer"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
