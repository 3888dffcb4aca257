// room_for_sitter: an empty seat with a back, a seat under a shelf, leg room blocked.
#include "engine/relations/room_for_sitter.h"

#include <catch2/catch.hpp>

#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

namespace {
struct Seat {
  test::SceneBuilder s;
  int seat, back;
  Seat() {
    seat = s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.42, Eigen::Vector3d::UnitY(), 0.4);
    back = s.plate({0, 0.2, 0.7}, Eigen::Vector3d::UnitX(), 0.42, Eigen::Vector3d::UnitZ(), 0.45);
  }
};
}  // namespace

TEST_CASE(
    "room_for_sitter: an empty seat leaves room, a shelf over it or a board in front does not") {
  const ParamSet params = ParamSet::defaults(roomForSitterSpec().params);
  const RelationImpl impl = roomForSitterImpl();
  Seat a;
  RelationResult r = impl.evaluate({a.s.scan, params, {{a.seat}, {a.back}, {}}});
  CHECK(r.holds);
  CHECK(r.value == 0.0);
  CHECK(r.grade == Approx(0.25));  // both volumes unseen without a space oracle: 0.5 × 0.5
  Seat b;
  b.s.plate({0, 0, 0.65}, Eigen::Vector3d::UnitX(), 0.42, Eigen::Vector3d::UnitY(), 0.4);
  r = impl.evaluate({b.s.scan, params, {{b.seat}, {b.back}, {}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("no room above the seat: ", 0) == 0);
  Seat c;  // a board across the front, below the seat
  c.s.plate({0, -0.35, 0.25}, Eigen::Vector3d::UnitX(), 0.42, Eigen::Vector3d::UnitZ(), 0.3);
  r = impl.evaluate({c.s.scan, params, {{c.seat}, {c.back}, {}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("no leg room in front of the seat: ", 0) == 0);
  // without a back there is no front: only the body volume is tested
  CHECK(impl.evaluate({c.s.scan, params, {{c.seat}, {}, {}}}).holds);
}

TEST_CASE("room_for_sitter: one sitter's room, not the whole of a long seat") {
  const ParamSet params = ParamSet::defaults(roomForSitterSpec().params);
  const RelationImpl impl = roomForSitterImpl();
  // a 1.6 m bench seat; a 0.3 m box on it at one end, or in the middle
  auto bench = [](double box_x) {
    test::SceneBuilder s;
    s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 1.6, Eigen::Vector3d::UnitY(), 0.45);
    s.plate({box_x, 0, 0.65}, Eigen::Vector3d::UnitX(), 0.3, Eigen::Vector3d::UnitY(), 0.3);
    return s;
  };
  // the box over the end leaves a sitter's 0.45 m in the middle free
  const test::SceneBuilder end = bench(0.6);
  RelationResult r = impl.evaluate({end.scan, params, {{0}, {}, {}}});
  CHECK(r.holds);
  CHECK(r.value == 0.0);
  const test::SceneBuilder middle = bench(0.0);
  r = impl.evaluate({middle.scan, params, {{0}, {}, {}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("no room above the seat: ", 0) == 0);
}

TEST_CASE("room_for_sitter: arms beside the sitter leave room, a box on the seat does not") {
  const ParamSet params = ParamSet::defaults(roomForSitterSpec().params);
  const RelationImpl impl = roomForSitterImpl();
  // arms 0.2 m above the seat, 3 cm inside its sides: in the room's edge strips
  Seat a;
  for (double x : {-0.165, 0.165}) a.s.stick({x, -0.2, 0.65}, {x, 0.15, 0.65}, 0.03);
  RelationResult r = impl.evaluate({a.s.scan, params, {{a.seat}, {a.back}, {}}});
  CHECK(r.holds);
  CHECK(r.value == 0.0);  // the core is free
  // the same arms with the whole room held to the core's bound (as before the core)
  ParamSet strict = params;
  test::setNumber(strict, "core_fraction", 1.0);
  r = impl.evaluate({a.s.scan, strict, {{a.seat}, {a.back}, {}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("no room above the seat: scan points block ", 0) == 0);
  // a 0.15 m box in the middle of the seat fills the core
  Seat b;
  b.s.plate({0, -0.03, 0.6}, Eigen::Vector3d::UnitX(), 0.15, Eigen::Vector3d::UnitY(), 0.15);
  r = impl.evaluate({b.s.scan, params, {{b.seat}, {b.back}, {}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("no room above the seat: scan points block ", 0) == 0);
  // boards along both sides, 6 cm into the room: more than an arm, beside the core
  Seat c;
  for (double x : {-0.14, 0.14})
    c.s.plate({x, -0.03, 0.6}, Eigen::Vector3d::UnitX(), 0.06, Eigen::Vector3d::UnitY(), 0.3);
  r = impl.evaluate({c.s.scan, params, {{c.seat}, {c.back}, {}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("no room beside the sitter above the seat: scan points block ", 0) == 0);
}
