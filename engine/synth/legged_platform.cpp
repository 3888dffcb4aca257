// Generator "legged_platform": a horizontal top on legs or on a column with a star base,
// optionally with a back rising from one edge. Non-valid variants: missing legs, legs
// that stop short of the floor, an obstacle standing on the top.
#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  TriangleMesh m;
  const double w = p.number("top_width"), d = p.number("top_depth");
  const double h = p.number("top_height"), t = p.number("top_thickness");
  const bool round = p.text("top_shape") == "round";
  if (!(w > 0 && d > 0 && t > 0 && h > t)) {
    throw InputError(
        "legged_platform: need top_width, top_depth, top_thickness > 0 and "
        "top_height > top_thickness");
  }
  const double under = h - t;  // height of the underside of the top
  if (round) {
    const double r = 0.5 * std::min(w, d);
    addLathe(m, "top", {{0, under}, {r, under}, {r, h}, {0, h}}, 48);
  } else {
    addBox(m, "top", {0, 0, under + 0.5 * t}, {0.5 * w, 0.5 * d, 0.5 * t});
  }

  if (p.text("support") == "star_base") {
    const double arm_t = p.number("star_arm_thickness");
    const double col_r = p.number("column_radius");
    addTube(m, "column", {{0, 0, 0.5 * arm_t}, {0, 0, under + 0.005}}, col_r, 16);
    const int arms = p.count("star_arms");
    const double reach = p.number("star_radius");
    for (int i = 0; i < arms; ++i) {
      const double a = 2 * M_PI * i / arms - M_PI / 2;
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix();
      addBox(m, "base_arm_" + std::to_string(i), rot * Eigen::Vector3d(0.5 * reach, 0, 0.5 * arm_t),
             {0.5 * reach, 0.5 * arm_t, 0.5 * arm_t}, rot);
    }
  } else {
    const int n = p.count("leg_count");
    const int missing = p.count("missing_legs");
    const int shortened = p.count("short_legs");
    if (n < 1 || missing < 0 || shortened < 0 || missing + shortened >= n) {
      throw InputError(
          "legged_platform: need leg_count >= 1 and missing_legs + short_legs < "
          "leg_count (at least one leg must reach the floor)");
    }
    const double inset = p.number("leg_inset"), r = p.number("leg_radius");
    const double short_by = p.number("short_by");
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d xy;
      if (n == 4 && !round) {
        // Front left, front right, back right, back left (the back is at +y).
        const double sx = (i == 0 || i == 3) ? -1 : 1, sy = i < 2 ? -1 : 1;
        xy = {sx * (0.5 * w - inset), sy * (0.5 * d - inset)};
      } else {
        const double a = -M_PI / 2 + 2 * M_PI * i / n + (n % 2 == 0 ? M_PI / n : 0.0);
        xy = {(0.5 * w - inset) * std::cos(a), (0.5 * d - inset) * std::sin(a)};
      }
      if (i < missing) continue;
      const double z0 = i < missing + shortened ? short_by : 0.0;
      addTube(m, "leg_" + std::to_string(i),
              {{xy.x(), xy.y(), z0}, {xy.x(), xy.y(), under + 0.005}}, r, 12);
    }
  }

  const double back_h = p.number("back_height");
  if (back_h > 0) {
    const double bt = p.number("back_thickness");
    const double tilt = p.number("back_tilt_deg") * M_PI / 180.0;
    const bool from_floor = p.flag("back_from_floor");
    const double z0 = from_floor ? 0.0 : h;
    const double len = h + back_h - z0;
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Vector3d base(0, 0.5 * d - 0.5 * bt, z0);
    addBox(m, "back", base + rot * Eigen::Vector3d(0, 0, 0.5 * len), {0.5 * w, 0.5 * bt, 0.5 * len},
           rot);
  }

  const double obstacle = p.number("obstacle_height");
  if (obstacle > 0) {
    const double ow = 0.5 * std::min(p.number("obstacle_width"), 0.9 * std::min(w, d));
    addBox(m, "obstacle", {0, -0.05 * d, h + 0.5 * obstacle}, {ow, ow, 0.5 * obstacle});
  }
  return m;
}

}  // namespace

Generator leggedPlatformGenerator() {
  Generator g;
  g.description =
      "a horizontal top (box or disc) on legs or on a column with a star base, with an "
      "optional back at the +y edge";
  g.params = {
      ParamSpec::number("top_width", 0.45, "m", "size of the top along x"),
      ParamSpec::number("top_depth", 0.45, "m", "size of the top along y (the back is at +y)"),
      ParamSpec::number("top_height", 0.45, "m", "height of the top surface above the floor"),
      ParamSpec::number("top_thickness", 0.03, "m", "thickness of the top"),
      ParamSpec::text("top_shape", "rect", {"rect", "round"}, "box top or disc top"),
      ParamSpec::text("support", "legs", {"legs", "star_base"}, "what carries the top"),
      ParamSpec::number("leg_count", 4, "count", "number of leg positions"),
      ParamSpec::number("leg_radius", 0.015, "m", "leg radius"),
      ParamSpec::number("leg_inset", 0.03, "m", "distance of the legs from the top's edge"),
      ParamSpec::number("missing_legs", 0, "count", "legs left out (the first ones, front first)"),
      ParamSpec::number("short_legs", 0, "count", "legs (after the missing ones) that stop short"),
      ParamSpec::number("short_by", 0.1, "m", "gap between a short leg and the floor"),
      ParamSpec::number("column_radius", 0.025, "m", "star base: radius of the column"),
      ParamSpec::number("star_arms", 5, "count", "star base: number of arms"),
      ParamSpec::number("star_radius", 0.3, "m", "star base: length of an arm"),
      ParamSpec::number("star_arm_thickness", 0.03, "m", "star base: arm height and width"),
      ParamSpec::number("back_height", 0.0, "m", "height of the back above the top (0: none)"),
      ParamSpec::number("back_thickness", 0.025, "m", "thickness of the back"),
      ParamSpec::number("back_tilt_deg", 5.0, "deg", "backwards tilt of the back"),
      ParamSpec::flag("back_from_floor", false, "the back starts at the floor (a headboard)"),
      ParamSpec::number("obstacle_height", 0.0, "m", "a box standing on the top (0: none)"),
      ParamSpec::number("obstacle_width", 0.25, "m", "side of that box"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
