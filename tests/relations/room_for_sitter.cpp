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
