// connected: shared parts, recorded connections, occlusion as a hypothesis, gaps.
#include "engine/relations/connected.h"

#include <catch2/catch.hpp>

#include "engine/relations/relation.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("connected: recorded connection, occlusion, gap and disconnection") {
  test::SceneBuilder s;
  const int a = s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int b = s.stick({0.15, 0.15, 0}, {0.15, 0.15, 0.44}, 0.03);  // 1 cm below the plate
  const int c = s.stick({0.5, 0, 0}, {0.5, 0, 0.44}, 0.03);          // 0.3 m away
  const ComponentSpec spec = connectedSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  const RelationImpl impl = connectedImpl();
  RelationResult r = impl.evaluate({s.scan, params, {{a}, {b}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(0.01).margin(0.001));
  CHECK(r.grade == Approx(1 - 0.5 * r.value / 0.02));
  r = impl.evaluate({s.scan, params, {{a}, {c}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "closest points 0.285 m apart (at most 0.020 m)");
  // the far leg hidden behind the seat: an occluded adjacency is a hypothesis of touching
  s.relate(a, c, Connection::kOccluded, 0.285);
  r = impl.evaluate({s.scan, params, {{a}, {c}}});
  CHECK(r.holds);
  CHECK(r.grade == Approx(0.8));
  CHECK(r.reason == "occluded adjacency: assumed touching where unseen");
  test::setNumber(params, "accept_occluded", 0);
  r = impl.evaluate({s.scan, params, {{a}, {c}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "only an occluded adjacency, and occlusion is not accepted");
  // a recorded adjacency across a real gap is not touching even when close
  s.relate(a, b, Connection::kDisconnected, 0.01);
  s.scan.relations[0].boundary_length = 12;
  CHECK_FALSE(impl.evaluate({s.scan, params, {{a}, {b}}}).holds);
  s.scan.relations[0].connection = Connection::kConnected;
  r = impl.evaluate({s.scan, params, {{a}, {b, c}}});
  CHECK(r.holds);
  CHECK(r.reason == "parts 0 and 1 are connected");
  CHECK(impl.evaluate({s.scan, params, {{a, b}, {b}}}).reason == "they share part 1");
}

TEST_CASE("connected: a support's contacts (legs extended unseen) touch the seat") {
  test::SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int leg = s.stick({0.17, 0.17, 0}, {0.17, 0.17, 0.35}, 0.03);  // ends 10 cm short
  const ParamSet params = ParamSet::defaults(connectedSpec().params);  // max_gap 2 cm
  const RelationImpl impl = connectedImpl();
  RelationCall call{s.scan, params, {{leg}, {seat}}};
  RelationResult r = impl.evaluate(call);
  CHECK_FALSE(r.holds);
  // the support's hypothesis says the leg goes on up to the seat's underside
  call.role_contacts = {{{0.17, 0.17, 0.45}}, {}};
  r = impl.evaluate(call);
  CHECK(r.holds);
  CHECK(r.grade == Approx(0.8));
  CHECK(r.reason ==
        "a contact its hypothesis gives is 0.000 m from the other part (at most 0.020 m)");
  // a contact that misses the seat does not
  call.role_contacts = {{{0.6, 0.6, 0.45}}, {}};
  CHECK_FALSE(impl.evaluate(call).holds);
}
