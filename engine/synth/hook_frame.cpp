// Generator "hook_frame": a triangle of thin rods standing in the xz plane (a bottom
// bar and two shoulders meeting at the top) with a hook above the apex.
#include <cmath>

#include "engine/core/error.h"
#include "engine/synth/generator.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

TriangleMesh build(const ParamSet& p) {
  const double w = p.number("width"), drop = p.number("shoulder_drop");
  const double r = p.number("rod_radius"), hook_r = p.number("hook_radius");
  const double stem = p.number("hook_stem");
  if (!(w > 0 && drop > 0 && r > 0 && hook_r > 2 * r && stem > 0)) {
    throw InputError(
        "hook_frame: need width, shoulder_drop, hook_stem > 0 and "
        "hook_radius > 2 rod_radius > 0");
  }
  TriangleMesh m;
  const Eigen::Vector3d left(-0.5 * w, 0, r), right(0.5 * w, 0, r), apex(0, 0, r + drop);
  addTube(m, "bar", {left, right}, r, 10);
  addTube(m, "shoulder_left", {left, apex}, r, 10);
  addTube(m, "shoulder_right", {right, apex}, r, 10);
  const Eigen::Vector3d top = apex + Eigen::Vector3d(0, 0, stem);
  std::vector<Eigen::Vector3d> hook{apex, top};
  // An open loop: from the stem's top over to the -x side and down again.
  const auto arc = arcPoints(top + Eigen::Vector3d(-hook_r, 0, 0), Eigen::Vector3d::UnitX(),
                             Eigen::Vector3d::UnitZ(), hook_r, 0.0, 1.25 * M_PI, 20);
  hook.insert(hook.end(), arc.begin() + 1, arc.end());
  addTube(m, "hook", hook, r, 10);
  return m;
}

}  // namespace

Generator hookFrameGenerator() {
  Generator g;
  g.description = "a triangle of thin rods upright in the xz plane with a hook above the apex";
  g.params = {
      ParamSpec::number("width", 0.42, "m", "length of the bottom bar"),
      ParamSpec::number("shoulder_drop", 0.13, "m", "height of the apex above the bar"),
      ParamSpec::number("rod_radius", 0.004, "m", "rod radius"),
      ParamSpec::number("hook_radius", 0.025, "m", "radius of the hook's loop"),
      ParamSpec::number("hook_stem", 0.03, "m", "straight piece between apex and hook"),
  };
  g.build = build;
  return g;
}

}  // namespace fclass::synth
