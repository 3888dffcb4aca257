#include "engine/synth/generator.h"

#include <catch2/catch.hpp>
#include <set>

#include "engine/core/error.h"
#include "engine/scanner/mesh_check.h"
#include "tests/synth/mesh_properties.h"

using namespace fclass::synth;

namespace {

ParamSet defaults(const Generator& g) {
  ParamSet p;
  for (const ParamSpec& s : g.params) {
    if (s.kind == ParamKind::kNumber) p.setNumber(s.name, s.number_default);
    if (s.kind == ParamKind::kFlag) p.setFlag(s.name, s.flag_default);
    if (s.kind == ParamKind::kText) p.setText(s.name, s.text_default);
  }
  return p;
}

std::set<std::string> parts(const fclass::TriangleMesh& m) {
  return {m.part_names.begin(), m.part_names.end()};
}

const Generator& gen(const std::string& id) {
  const Generator* g = generators().find(id);
  REQUIRE(g != nullptr);
  return *g;
}

}  // namespace

TEST_CASE("the registry holds the generic shape generators") {
  CHECK(generators().ids() ==
        std::vector<std::string>{"canopy_shaft", "handled_roller", "hook_frame", "legged_platform",
                                 "revolved_dish", "revolved_vessel", "strap_box",
                                 "upholstered_block", "winged_fuselage"});
}

TEST_CASE("every generator's defaults make a valid mesh of closed parts standing on z = 0") {
  for (const auto& [id, g] : generators()) {
    INFO(id);
    CHECK_FALSE(g.description.empty());
    std::set<std::string> names;
    for (const ParamSpec& s : g.params) {
      CHECK(names.insert(s.name).second);  // no duplicate parameter
      CHECK_FALSE(s.doc.empty());
      CHECK_FALSE(s.units.empty());
    }
    const fclass::TriangleMesh m = g.build(defaults(g));
    CHECK_NOTHROW(fclass::checkMesh(m, id));
    for (size_t p = 0; p < m.part_names.size(); ++p) {
      INFO(m.part_names[p]);
      CHECK(fclass::test::isClosed(m, static_cast<std::int32_t>(p)));
    }
    CHECK(m.bounds().min().z() == Approx(0.0).margin(1e-3));  // faceted round parts
    CHECK(fclass::test::signedVolume(m) > 0);
  }
}

TEST_CASE("legged_platform: legs, star base, back and the non-valid variants") {
  const Generator& g = gen("legged_platform");
  ParamSet p = defaults(g);
  p.setNumber("back_height", 0.4);
  auto four = g.build(p);
  CHECK(parts(four) == std::set<std::string>{"top", "leg_0", "leg_1", "leg_2", "leg_3", "back"});
  CHECK(four.bounds().max().z() == Approx(0.85).margin(0.01));
  CHECK(four.partBounds(four.partId("top")).max().z() == Approx(0.45));

  p.setNumber("missing_legs", 1);
  const auto missing = g.build(p);
  CHECK(parts(missing) == std::set<std::string>{"top", "leg_1", "leg_2", "leg_3", "back"});

  p.setNumber("missing_legs", 0);
  p.setNumber("short_legs", 2);
  p.setNumber("short_by", 0.12);
  auto shortened = g.build(p);
  CHECK(shortened.partBounds(shortened.partId("leg_0")).min().z() == Approx(0.12));
  CHECK(shortened.partBounds(shortened.partId("leg_1")).min().z() == Approx(0.12));
  CHECK(shortened.partBounds(shortened.partId("leg_2")).min().z() == Approx(0.0));

  p.setNumber("short_legs", 4);
  CHECK_THROWS_AS(g.build(p), fclass::InputError);
  p.setNumber("short_legs", 0);

  p.setNumber("obstacle_height", 0.3);
  auto blocked = g.build(p);
  const auto obstacle = blocked.partBounds(blocked.partId("obstacle"));
  CHECK(obstacle.min().z() == Approx(0.45));
  CHECK(obstacle.max().z() == Approx(0.75));

  ParamSet star = defaults(g);
  star.setText("support", "star_base");
  const auto office = g.build(star);
  CHECK(parts(office) == std::set<std::string>{"top", "column", "base_arm_0", "base_arm_1",
                                               "base_arm_2", "base_arm_3", "base_arm_4"});
  ParamSet three = defaults(g);
  three.setNumber("leg_count", 3);
  CHECK(parts(g.build(three)).count("leg_2") == 1);
}

TEST_CASE("revolved_vessel: handle, blocked handle, lid and stem") {
  const Generator& g = gen("revolved_vessel");
  ParamSet p = defaults(g);
  CHECK(parts(g.build(p)) == std::set<std::string>{"body"});
  p.setFlag("handle", true);
  auto mug = g.build(p);
  CHECK(parts(mug) == std::set<std::string>{"body", "handle"});
  // The handle stands off the +x side by its reach.
  CHECK(mug.partBounds(mug.partId("handle")).max().x() ==
        Approx(0.04 - 0.002 + 0.03 + 0.006).margin(1e-3));
  p.setFlag("handle_blocked", true);
  auto blocked = g.build(p);
  const auto blocker = blocked.partBounds(blocked.partId("blocker"));
  CHECK(blocker.min().x() < 0.04);  // from the wall ...
  CHECK(blocker.max().x() > 0.06);  // ... across the opening
  p = defaults(g);
  p.setFlag("lid", true);
  auto closed = g.build(p);
  CHECK(closed.partBounds(closed.partId("lid")).min().z() == Approx(0.1));
  p = defaults(g);
  p.setNumber("stem_height", 0.07);
  auto wine = g.build(p);
  CHECK(parts(wine) == std::set<std::string>{"body", "foot", "stem"});
  CHECK(wine.partBounds(wine.partId("body")).min().z() == Approx(0.075));
}

TEST_CASE("winged_fuselage: two wings and both stabilizers, either removable") {
  const Generator& g = gen("winged_fuselage");
  ParamSet p = defaults(g);
  auto plane = g.build(p);
  CHECK(parts(plane) == std::set<std::string>{"fuselage", "wing_left", "wing_right",
                                              "stabilizer_h_left", "stabilizer_h_right",
                                              "stabilizer_v"});
  CHECK(plane.partBounds(plane.partId("stabilizer_h_left")).max().y() == Approx(0.075));
  CHECK(plane.partBounds(plane.partId("wing_left")).max().y() > 0.15);
  CHECK(plane.partBounds(plane.partId("wing_right")).min().y() < -0.15);
  p.setFlag("vertical_stabilizer", false);
  CHECK(parts(g.build(p)).count("stabilizer_v") == 0);
}

TEST_CASE("the other generators name their parts") {
  CHECK(parts(gen("handled_roller").build(defaults(gen("handled_roller")))) ==
        std::set<std::string>{"body", "handle_left", "handle_right"});
  CHECK(parts(gen("canopy_shaft").build(defaults(gen("canopy_shaft")))) ==
        std::set<std::string>{"canopy", "shaft", "handle"});
  CHECK(parts(gen("hook_frame").build(defaults(gen("hook_frame")))) ==
        std::set<std::string>{"bar", "shoulder_left", "shoulder_right", "hook"});
  CHECK(parts(gen("strap_box").build(defaults(gen("strap_box")))) ==
        std::set<std::string>{"body", "handle_0", "handle_1"});
  CHECK(parts(gen("upholstered_block").build(defaults(gen("upholstered_block")))) ==
        std::set<std::string>{"base", "back", "arm_left", "arm_right"});
  CHECK(parts(gen("revolved_dish").build(defaults(gen("revolved_dish")))) ==
        std::set<std::string>{"dish"});
}

TEST_CASE("ParamSet refuses undeclared names") {
  ParamSet p;
  p.setNumber("a", 2.6);
  CHECK(p.count("a") == 3);
  CHECK_THROWS_AS(p.number("b"), std::logic_error);
  CHECK_THROWS_AS(p.flag("a"), std::logic_error);
  p.setText("t", "x");
  p.setFlag("f", true);
  CHECK(p.str() == "a=2.6 f=true t=x");
}
