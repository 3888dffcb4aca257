// placeable on constructed plates: dimensions, deformation, clearance against the scan,
// side-by-side members, the attachment cue; and the seat height range read from YAML.
#include "engine/recognizers/placeable.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/model/bundled_paths.h"
#include "engine/model/model_library.h"
#include "engine/recognizers/builtin_catalog.h"
#include "engine/recognizers/cue_ids.h"
#include "engine/relations/part_geometry.h"
#include "tests/parts/synthetic_shapes.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::SceneBuilder;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  ComponentSpec spec = placeableSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  DesignPattern single, plates, sticks, level;
  std::vector<const DesignPattern*> patterns;
  Fixture() {
    const std::vector<ParamSpec>& side = spec.realization("side_by_side")->params;
    single = test::pattern("single_plate", "single_plate", 0.8, {});
    plates = test::pattern("side_by_side_plates", "side_by_side", 0.15, side);
    sticks = test::pattern("side_by_side_sticks", "side_by_side", 0.05, side, {{"min_members", 3}});
    ParamValue m = sticks.params.get("members");
    m.text = "sticks";
    sticks.params.set("members", m);
    m.text = "plates";
    plates.params.set("members", m);
    patterns = {&single, &plates, &sticks};
  }
  /// single_plate and level_sub_surface only, with a seat's max_deformation (0.12).
  void withLevelSubSurface() {
    level = test::pattern("level_sub_surface", "level_sub_surface", 0.05, {});
    patterns = {&single, &level};
    test::setNumber(params, "max_deformation", 0.12);
  }
  std::vector<Hypothesis> run(const SegmentedScan& scan, const CueSet& cues = {}) const {
    RecognizerCall call{scan, params, patterns, cues};
    return placeableImpl().propose(call);
  }
};

const Hypothesis* find(const std::vector<Hypothesis>& hs, const std::vector<int>& parts) {
  for (const Hypothesis& h : hs)
    if (h.primitives == parts) return &h;
  return nullptr;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("placeable: a horizontal plate is measured and publishes the supported surface") {
  Fixture f;
  SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.5, Eigen::Vector3d::UnitY(), 0.4);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  const Hypothesis& h = hs[0];
  CHECK(h.accepted());
  CHECK(h.pattern == "single_plate");
  CHECK(h.measurements.at("area") == Approx(0.2));
  CHECK(h.measurements.at("length") == Approx(0.5));
  CHECK(h.measurements.at("width") == Approx(0.4));
  CHECK(h.measurements.at("height_above_ground") == Approx(0.45));
  CHECK(h.measurements.at("tilt") == Approx(0.0).margin(1e-9));
  CHECK(h.grade == Approx(1.0));
  REQUIRE(h.cues_out.size() == 2);
  CHECK(h.cues_out[0].id == cues::kSupportedSurface);
  CHECK(h.cues_out[0].parts == std::vector<int>{seat});
  CHECK(h.cues_out[0].value == Approx(0.45));
  CHECK(h.cues_out[1].id == cues::kAttachment);
}

TEST_CASE("placeable: a shell's level piece is a surface, a ring's rim is not") {
  Fixture f;
  f.withLevelSubSurface();
  SceneBuilder s;
  // A tub chair in one deformed part: a 0.46 x 0.44 m seat at 0.42 m, a back 0.4 m high
  // at its rear edge, an arm 0.2 m high along each side.
  const int tub = s.cloud(test::tubChair(), PartKind::kPlate, 0.2 + 0.18 + 2 * 0.088, true);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* seat = nullptr;
  for (const Hypothesis& h : hs)
    if (h.pattern == "level_sub_surface") seat = &h;
  REQUIRE(seat != nullptr);
  CHECK(seat->primitives == std::vector<int>{tub});
  CHECK(seat->accepted());
  CHECK(seat->measurements.at("height_above_ground") == Approx(0.42).margin(0.01));
  CHECK(seat->measurements.at("length") == Approx(0.46).margin(0.03));
  CHECK(seat->measurements.at("width") == Approx(0.44).margin(0.03));
  CHECK(seat->measurements.at("area") == Approx(0.2).epsilon(0.15));
  CHECK(seat->measurements.at("tilt") == Approx(0).margin(0.03));
  CHECK(seat->measurements.at("sub_surface_share") < 0.6);
  // The supported surface is the seat's: its centre, not the shell's.
  REQUIRE_FALSE(seat->cues_out.empty());
  CHECK(seat->cues_out[0].value == Approx(0.42).margin(0.01));

  // A level foot ring round an empty middle (outer radius 0.3 m, inner 0.22 m) joined to
  // an upright column in one part.
  SceneBuilder r;
  std::vector<Eigen::Vector3d> ring = test::levelRing(0.22, 0.3, 0.3);
  const std::vector<Eigen::Vector3d> column =
      test::parallelogram({-0.03, 0.25, 0.3}, {0.06, 0, 0}, {0, 0, 0.6});
  ring.insert(ring.end(), column.begin(), column.end());
  r.cloud(ring, PartKind::kPlate, 0.13 + 0.036, true);
  const Hypothesis* rim = nullptr;
  const std::vector<Hypothesis> ring_hs = f.run(r.scan);
  for (const Hypothesis& h : ring_hs)
    if (h.pattern == "level_sub_surface") rim = &h;
  REQUIRE(rim != nullptr);
  CHECK_FALSE(rim->accepted());
  CHECK(std::regex_search(rim->rejection,
                          std::regex("^its level piece fills [0-9]+% of its middle \\(a rim round "
                                     "an opening; at least 50%\\)$")));

  // A proper (planar) plate is single_plate's alone.
  SceneBuilder p;
  p.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.5, Eigen::Vector3d::UnitY(), 0.4);
  const std::vector<Hypothesis> flat = f.run(p.scan);
  REQUIRE(flat.size() == 1);
  CHECK(flat[0].pattern == "single_plate");
}

TEST_CASE("placeable: a deformed plate beyond max_deformation is rejected") {
  Fixture f;
  SceneBuilder s;
  const int p = s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.5, Eigen::Vector3d::UnitY(), 0.4);
  s.part(p).deformation = 0.2;
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "deformation 0.2 above max_deformation 0.05");
}

TEST_CASE("placeable: clearance above is tested against the scan's points") {
  Fixture f;
  test::setNumber(f.params, "clearance_above", 0.25);
  SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  // nothing above, but without a space oracle nothing is known to be free either
  CHECK(hs[0].measurements.at("clearance_blocked_fraction") == 0.0);
  CHECK(hs[0].measurements.at("clearance_unknown_fraction") == Approx(1.0));
  CHECK(hs[0].grades.at("clearance_above") == Approx(0.5));
  // a box standing on the seat covers it
  s.plate({0, 0, 0.6}, Eigen::Vector3d::UnitX(), 0.3, Eigen::Vector3d::UnitY(), 0.3);
  hs = f.run(s.scan);
  const Hypothesis* h = find(hs, {seat});
  REQUIRE(h != nullptr);
  CHECK_FALSE(h->accepted());
  CHECK(h->rejection.rfind("covered: ", 0) == 0);
  CHECK(h->rejection.find("within 0.250 m above the surface") != std::string::npos);
}

TEST_CASE("placeable: sticks side by side form one surface") {
  Fixture f;
  SceneBuilder s;
  std::vector<int> slats;
  for (int i = 0; i < 4; ++i) {
    const double y = -0.15 + 0.1 * i;
    slats.push_back(s.stick({-0.25, y, 0.45}, {0.25, y, 0.45}, 0.08));
  }
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(!hs.empty());
  CHECK(hs[0].accepted());
  CHECK(hs[0].pattern == "side_by_side_sticks");
  CHECK(hs[0].primitives == slats);
  CHECK(hs[0].measurements.at("height_above_ground") == Approx(0.45));
  CHECK(hs[0].measurements.at("tilt") == Approx(0.0).margin(0.01));
  CHECK(hs[0].grade == Approx(std::sqrt(0.05 / 0.8)));
}

TEST_CASE("placeable: the attachment cue keeps only surfaces connected to it") {
  Fixture f;
  test::setDistribution(f.params, "tilt",
                        Distribution::gaussian(M_PI / 2, 0.35, Dimension::kAngle));
  SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int back =
      s.plate({0, 0.2, 0.7}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.45);
  const int wall =
      s.plate({0, 1.2, 0.7}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.45);
  CueSet cues;
  Cue c;
  c.id = cues::kAttachment;
  c.parts = {seat};
  cues.add(c);
  const std::vector<Hypothesis> hs = f.run(s.scan, cues);
  REQUIRE(!hs.empty());
  CHECK(hs[0].primitives == std::vector<int>{back});
  CHECK(hs[0].accepted());
  const Hypothesis* w = find(hs, {wall});
  REQUIRE(w != nullptr);
  CHECK(w->rejection ==
        "not connected to the attachment [0]: closest points 1.000 m apart (at most 0.030 m)");
  const Hypothesis* self = find(hs, {seat});
  REQUIRE(self != nullptr);
  CHECK(self->rejection == "uses a part of the attachment [0]");
}

TEST_CASE("placeable: the seat height range in the class file decides which seats pass") {
  // the bundled class file, and a copy whose seat height range is raised; loaded at run
  // time, no rebuild
  const std::string bundled = bundledClassesDir() + "/chair.yaml";
  const std::string text = slurp(bundled);
  const std::regex range("height_above_ground: \\{trapezoid: \\[0\\.25, 0\\.35, 0\\.62, 0\\.95\\]");
  REQUIRE(std::regex_search(text, range));
  const fs::path dir = fs::temp_directory_path() / "fclass_placeable_yaml";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "chair.yaml");
    out << std::regex_replace(text, range, "height_above_ground: {trapezoid: [0.7, 0.8, 1.0, 1.1]",
                              std::regex_constants::format_first_only);
  }
  SceneBuilder s;
  const int low =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.42, Eigen::Vector3d::UnitY(), 0.4);
  const int high =
      s.plate({2, 0, 1.0}, Eigen::Vector3d::UnitX(), 0.42, Eigen::Vector3d::UnitY(), 0.4);
  auto seats = [&](const std::string& classes) {
    const ModelLibrary lib = loadModelLibrary({classes, bundledPatternsDir()}, builtinCatalog());
    const ClassModel* chair = lib.findClass("chair");
    REQUIRE(chair != nullptr);
    const PartModel* seat = chair->part("seat");
    REQUIRE(seat != nullptr);
    CueSet none;
    RecognizerCall call{s.scan, seat->params,
                        selectPatterns(*lib.patternsFor("placeable"), seat->design_patterns), none};
    std::vector<int> passed;
    std::string why_not;
    for (const Hypothesis& h : placeableImpl().propose(call)) {
      if (h.accepted())
        passed.push_back(h.primitives.front());
      else if (h.primitives == std::vector<int>{low} || h.primitives == std::vector<int>{high})
        why_not = h.rejection;
    }
    return std::make_pair(passed, why_not);
  };
  const auto [bundled_pass, bundled_why] = seats(bundledClassesDir());
  CHECK(bundled_pass == std::vector<int>{low});
  CHECK(bundled_why == "height_above_ground = 1.000 m outside trapezoid[0.25, 0.35, 0.62, 0.95] m");
  const auto [raised_pass, raised_why] = seats(dir.string());
  CHECK(raised_pass == std::vector<int>{high});
  CHECK(raised_why == "height_above_ground = 0.450 m outside trapezoid[0.7, 0.8, 1, 1.1] m");
  fs::remove_all(dir);
}

TEST_CASE("placeable: contact points of the support may lie off the surface by the depth noise") {
  // A seat 0.45 m up and a support whose top was measured 5 cm below it (a leg-to-seat
  // joint read by a Kinect at 3.5 m, where one sigma of depth is 1.8 cm).
  Fixture f;
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -3.5, 0.45);
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  CueSet cues;
  Cue top;
  top.id = cues::kSupportTop;
  top.points = {Eigen::Vector3d(0.15, 0.15, 0.40)};
  cues.add(top);
  const std::vector<Hypothesis> kinect = f.run(s.scan, cues);
  REQUIRE(find(kinect, {seat}) != nullptr);
  CHECK(find(kinect, {seat})->accepted());
  // A sensor without range-dependent noise: only max_attachment_gap (3 cm) is allowed.
  s.scan.depth_noise.per_m2 = 0;
  const std::vector<Hypothesis> laser = f.run(s.scan, cues);
  REQUIRE(find(laser, {seat}) != nullptr);
  CHECK(find(laser, {seat})->rejection ==
        "a contact point of the support is 0.050 m from the surface (at most 0.030 m)");
}

TEST_CASE(
    "placeable: a back at the seat's edge, read into it by the depth noise, leaves it clear") {
  // A 40 x 40 cm seat seen from 3.5 m, its back read 6 cm inside the seat's rear edge:
  // 2 cm into the clearance box over 80 % of the seat, less than two sigma of a Kinect's
  // depth noise there (3.9 cm).
  Fixture f;
  test::setNumber(f.params, "clearance_above", 0.25);
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -3.5, 0.8);
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  s.plate({0, 0.14, 0.7}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.45);
  const std::vector<Hypothesis> with_noise = f.run(s.scan);
  const Hypothesis* kinect = find(with_noise, {seat});
  REQUIRE(kinect != nullptr);
  CHECK(kinect->accepted());
  CHECK(kinect->measurements.at("clearance_blocked_fraction") == 0.0);
  // Read by a sensor without range-dependent noise, the back stands on the seat.
  s.scan.depth_noise.per_m2 = 0;
  const std::vector<Hypothesis> without_noise = f.run(s.scan);
  const Hypothesis* exact = find(without_noise, {seat});
  REQUIRE(exact != nullptr);
  CHECK(exact->rejection.rfind("covered: scan points block 16 of 256 columns (6.2%)", 0) == 0);
}

TEST_CASE("placeable: a flat plate below min_deformation is rejected") {
  Fixture f;
  test::setNumber(f.params, "min_deformation", 0.015);
  SceneBuilder s;
  const int flat =
      s.plate({0, 0, 0.75}, Eigen::Vector3d::UnitX(), 0.7, Eigen::Vector3d::UnitY(), 0.7);
  s.part(flat).deformation = 0.005;
  const int dome =
      s.plate({2, 0, 0.75}, Eigen::Vector3d::UnitX(), 0.7, Eigen::Vector3d::UnitY(), 0.7);
  s.part(dome).deformation = 0.04;
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* top = find(hs, {flat});
  REQUIRE(top);
  CHECK(top->rejection == "deformation 0.005 below min_deformation 0.015");
  const Hypothesis* canopy = find(hs, {dome});
  REQUIRE(canopy);
  CHECK(canopy->accepted());
}

namespace {

/// A board 1.2 x 0.4 m standing upright at the back of a seat, as the segmentation reports
/// a long one: a stick along its length (a sofa's back cushion).
int uprightStrip(SceneBuilder& s) {
  const int id =
      s.plate({0, 0.3, 0.7}, Eigen::Vector3d::UnitX(), 1.2, Eigen::Vector3d::UnitZ(), 0.4);
  PrimitivePart& p = s.part(id);
  p.kind = PartKind::kStick;
  p.direction = Eigen::Vector3d::UnitX();
  return id;
}

}  // namespace

TEST_CASE("placeable: a flat strip the segmentation calls a stick is a surface, a rod is not") {
  Fixture f;
  SceneBuilder s;
  const int strip = uprightStrip(s);
  const int rod = s.stick({-0.6, -0.3, 0.45}, {0.6, -0.3, 0.45}, 0.04);
  REQUIRE(isFlatStrip(s.scan.parts[strip]));
  REQUIRE_FALSE(isFlatStrip(s.scan.parts[rod]));
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* h = find(hs, {strip});
  REQUIRE(h != nullptr);
  CHECK(h->pattern == "single_plate");
  // its normal is the board's, not its long axis: upright, a back's tilt
  CHECK(h->measurements.at("tilt") == Approx(M_PI / 2).margin(1e-6));
  CHECK(h->measurements.at("length") == Approx(1.2).margin(0.01));
  CHECK(h->measurements.at("width") == Approx(0.4).margin(0.01));
  CHECK(find(hs, {rod}) == nullptr);
}

TEST_CASE("placeable: a strip that fills a third of its rectangle is a cross, not a board") {
  SceneBuilder s;
  const int strip = uprightStrip(s);
  CHECK(isFlatStrip(s.scan.parts[strip]));
  s.part(strip).area = 0.3 * 1.2 * 0.4;  // two sticks merged across each other
  CHECK_FALSE(isFlatStrip(s.scan.parts[strip]));
  s.part(strip).area = 1.2 * 0.4;
  s.part(strip).extents(2) = 0.15;  // as thick as a third of its width: a beam
  CHECK_FALSE(isFlatStrip(s.scan.parts[strip]));
}

TEST_CASE("placeable: max_length_to_width keeps long surfaces out of a round part") {
  Fixture f;
  test::setNumber(f.params, "max_length_to_width", 1.6);
  SceneBuilder s;
  const int round =
      s.plate({0, 0, 0.02}, Eigen::Vector3d::UnitX(), 0.26, Eigen::Vector3d::UnitY(), 0.25, 0.005);
  const int wing =
      s.plate({0.5, 0, 0.05}, Eigen::Vector3d::UnitX(), 0.3, Eigen::Vector3d::UnitY(), 0.1, 0.005);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(find(hs, {round}) != nullptr);
  CHECK(find(hs, {round})->accepted());
  REQUIRE(find(hs, {wing}) != nullptr);
  CHECK(find(hs, {wing})->rejection ==
        "length 0.300 m is 3 times the width (at most max_length_to_width 1.6)");
}

TEST_CASE("placeable: bent_frame takes a bent stick as one surface, with its plane's normal") {
  Fixture f;
  const DesignPattern bent = test::pattern("bent_frame", "bent_frame", 0.04, {});
  f.patterns = {&bent};
  SceneBuilder s;
  // A bentwood back: a loop bent in the upright plane y = 0.2, from the seat up and back.
  const int loop =
      s.polyline({{-0.2, 0.2, 0.45}, {-0.2, 0.2, 0.85}, {0.2, 0.2, 0.85}, {0.2, 0.2, 0.45}}, 0.02);
  const int leg = s.stick({0, 0, 0}, {0, 0, 0.4}, 0.03);  // straight: not a frame
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == std::vector<int>{loop});
  CHECK(hs[0].pattern == "bent_frame");
  CHECK(hs[0].measurements.at("tilt") == Approx(M_PI / 2).margin(1e-3));
  CHECK(hs[0].measurements.at("height_above_ground") == Approx(0.72).margin(0.02));
  CHECK(find(hs, {leg}) == nullptr);
}

TEST_CASE("placeable: a piece of a larger level surface is no surface of its own") {
  Fixture f;
  SceneBuilder s;
  // a mattress the segmentation cut in two at a fold of its cover: a 1.4 × 1.4 m piece
  // and a 0.5 × 0.4 m one beside it, level with it and connected
  const int big =
      s.plate({0, 0, 0.46}, Eigen::Vector3d::UnitX(), 1.4, Eigen::Vector3d::UnitY(), 1.4);
  const int piece =
      s.plate({0.95, 0, 0.465}, Eigen::Vector3d::UnitX(), 0.5, Eigen::Vector3d::UnitY(), 0.4);
  // an armrest 20 cm above the piece's level, connected to it, continues nothing
  const int arm =
      s.plate({0.95, 0.3, 0.665}, Eigen::Vector3d::UnitX(), 0.5, Eigen::Vector3d::UnitY(), 0.2);
  s.relate(big, piece, Connection::kConnected);
  s.relate(piece, arm, Connection::kConnected);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* hp = find(hs, {piece});
  REQUIRE(hp != nullptr);
  CHECK(hp->rejection == "it continues level into the larger plate 0: a piece of that surface");
  const Hypothesis* hb = find(hs, {big});
  REQUIRE(hb != nullptr);
  CHECK(hb->accepted());
  const Hypothesis* ha = find(hs, {arm});
  REQUIRE(ha != nullptr);
  CHECK(ha->accepted());

  // the same piece 3.5 cm below the big one's top (more than 1 cm and two sigma of noise,
  // 5 mm at 1.9 m) is a step, not its continuation
  SceneBuilder step;
  const int big2 =
      step.plate({0, 0, 0.46}, Eigen::Vector3d::UnitX(), 1.4, Eigen::Vector3d::UnitY(), 1.4);
  const int low =
      step.plate({0.95, 0, 0.425}, Eigen::Vector3d::UnitX(), 0.5, Eigen::Vector3d::UnitY(), 0.4);
  step.relate(big2, low, Connection::kConnected);
  const std::vector<Hypothesis> stepped = f.run(step.scan);
  REQUIRE(find(stepped, {low}) != nullptr);
  CHECK(find(stepped, {low})->accepted());
}

TEST_CASE("placeable: a level piece continuing into a plate beside it is one surface with it") {
  Fixture f;
  f.withLevelSubSurface();
  SceneBuilder s;
  // A 0.38 x 0.36 m stool seat at 0.7 m cut across by the segmentation: its front 0.2 m a
  // plate of its own, its rear 0.16 m one part with the 0.3 m back rising from its edge.
  const int front =
      s.plate({0, -0.08, 0.7}, Eigen::Vector3d::UnitX(), 0.38, Eigen::Vector3d::UnitY(), 0.2);
  std::vector<Eigen::Vector3d> rear =
      test::parallelogram({-0.19, 0.02, 0.7}, {0.38, 0, 0}, {0, 0.16, 0});
  const std::vector<Eigen::Vector3d> back =
      test::parallelogram({-0.19, 0.18, 0.7}, {0.38, 0, 0}, {0, 0, 0.3});
  rear.insert(rear.end(), back.begin(), back.end());
  const int shell = s.cloud(rear, PartKind::kPlate, 0.38 * 0.46, true);
  s.relate(front, shell, Connection::kConnected);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  // the front alone is too narrow a seat for the graded width
  const Hypothesis* both = find(hs, {front, shell});
  REQUIRE(both != nullptr);
  CHECK(both->pattern == "level_sub_surface");
  CHECK(both->accepted());
  CHECK(both->measurements.at("length") == Approx(0.38).margin(0.02));
  CHECK(both->measurements.at("width") == Approx(0.36).margin(0.02));
  CHECK(both->measurements.at("area") == Approx(0.38 * 0.36).epsilon(0.15));
  CHECK(both->measurements.at("height_above_ground") == Approx(0.7).margin(0.01));
  CHECK(both->measurements.at("tilt") == Approx(0).margin(0.03));
  for (const Hypothesis& h : hs)  // the level piece is not graded on its own
    CHECK_FALSE((h.pattern == "level_sub_surface" && h.primitives == std::vector<int>{shell}));
}

namespace {

/// A canopy's top and, round it, four gores sloping `slope` (rad) down and away from it
/// (a cone split at its ribs), 0.3 m square each, centred at height 1.6 m; with
/// `inward`, the gores rise from the top's edges instead (a bowl, or a shell's seat and
/// its back and arms leaning together). The top comes first, then the gores.
std::vector<int> panelsRound(SceneBuilder& s, double slope, bool inward) {
  const double side = 0.3, z = 1.6;
  std::vector<int> ids = {
      s.plate({0, 0, z}, Eigen::Vector3d::UnitX(), side, Eigen::Vector3d::UnitY(), side)};
  const double drop = inward ? -std::sin(slope) : std::sin(slope);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d out(std::cos(k * M_PI / 2), std::sin(k * M_PI / 2), 0);
    const Eigen::Vector3d across(-out.y(), out.x(), 0);
    const Eigen::Vector3d down_slope = (std::cos(slope) * out - drop * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d centre =
        Eigen::Vector3d(0, 0, z) + out * side / 2 + down_slope * (side / 2 + 0.005);
    ids.push_back(s.plate(centre, down_slope, side, across, side));
  }
  return ids;
}

DesignPattern panelsPattern(const ComponentSpec& spec) {
  DesignPattern p =
      test::pattern("panels", "side_by_side", 0.02, spec.realization("side_by_side")->params,
                    {{"max_member_angle", 60 * M_PI / 180}, {"sheds_outward", 1}});
  ParamValue m = p.params.get("members");
  m.text = "plates";
  p.params.set("members", m);
  return p;
}

}  // namespace

TEST_CASE("placeable: panels meeting at creases are one surface when they slope off its edges") {
  Fixture f;
  const DesignPattern panels = panelsPattern(f.spec);
  f.patterns = {&f.single, &panels};
  test::setNumber(f.params, "max_deformation", 0.5);
  SceneBuilder dome;
  const std::vector<int> gores = panelsRound(dome, 30 * M_PI / 180, false);
  const std::vector<Hypothesis> hs = f.run(dome.scan);
  const Hypothesis* canopy = find(hs, gores);
  REQUIRE(canopy);
  CHECK(canopy->accepted());
  CHECK(canopy->pattern == "panels");
  CHECK(canopy->measurements.at("area") == Approx(5 * 0.09));
  // the relative prior 0.02 / 0.8 under the square root, a full conformance
  CHECK(canopy->grade == Approx(std::sqrt(0.02 / 0.8)).epsilon(0.02));

  // parallel groups only (max_member_angle at its default): no group forms
  const DesignPattern parallel = test::pattern("side_by_side_plates", "side_by_side", 0.02,
                                               f.spec.realization("side_by_side")->params);
  f.patterns = {&parallel};
  CHECK(find(f.run(dome.scan), gores) == nullptr);

  // the same panels rising from the top's edges: they lean toward the centre
  f.patterns = {&f.single, &panels};
  SceneBuilder bowl;
  const std::vector<int> sides = panelsRound(bowl, 30 * M_PI / 180, true);
  const std::vector<Hypothesis> bowl_hs = f.run(bowl.scan);
  const Hypothesis* shell = find(bowl_hs, sides);
  REQUIRE(shell);
  CHECK_FALSE(shell->accepted());
  CHECK(shell->rejection ==
        "panel 1 leans toward the surface's centre: a bowl or a shell, not a surface sloping off "
        "its edges");
}

namespace {

/// A plate's rim as a bent stick: an arc of radius `r` (m) round (cx, 0) at height z,
/// from angle `from` to `to` (rad), 2 cm thick.
std::vector<Eigen::Vector3d> rimArc(double r, double from, double to, double z, double cx = 0) {
  std::vector<Eigen::Vector3d> path;
  const int n = std::max(2, int((to - from) / 0.15));
  for (int i = 0; i <= n; ++i) {
    const double a = from + (to - from) * i / n;
    path.push_back({cx + r * std::cos(a), r * std::sin(a), z});
  }
  return path;
}

}  // namespace

TEST_CASE("placeable: rim_ring reads a dish's rim as the disc inside it, an arc or a strip not") {
  Fixture f;
  const DesignPattern rim = test::pattern("rim_ring", "rim_ring", 0.02, {});
  f.patterns = {&rim};
  // A 0.24 m plate whose well the support plane took: 270 deg of its rim are seen.
  SceneBuilder s;
  const int ring = s.polyline(rimArc(0.12, -0.75 * M_PI, 0.75 * M_PI, 0.015), 0.02);
  std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == std::vector<int>{ring});
  CHECK(hs[0].pattern == "rim_ring");
  CHECK(hs[0].accepted());
  CHECK(hs[0].measurements.at("area") == Approx(M_PI * 0.12 * 0.12).epsilon(0.05));
  CHECK(hs[0].measurements.at("length") == Approx(0.24).epsilon(0.03));
  CHECK(hs[0].measurements.at("width") == Approx(0.24).epsilon(0.03));
  CHECK(hs[0].measurements.at("height_above_ground") == Approx(0.015).margin(0.002));
  CHECK(hs[0].measurements.at("tilt") == Approx(0).margin(1e-9));
  REQUIRE_FALSE(hs[0].cues_out.empty());
  CHECK(hs[0].cues_out[0].point.head<2>().norm() < 0.005);  // the disc's centre

  // The same rim tilted 40 deg (a plate leaning on something) is graded by that tilt.
  SceneBuilder t;
  std::vector<Eigen::Vector3d> tilted = rimArc(0.12, -0.75 * M_PI, 0.75 * M_PI, 0);
  for (Eigen::Vector3d& q : tilted)
    q = Eigen::AngleAxisd(40 * M_PI / 180, Eigen::Vector3d::UnitX()) * q +
        Eigen::Vector3d(0, 0, 0.1);
  t.polyline(tilted, 0.02);
  hs = f.run(t.scan);
  REQUIRE(hs.size() == 1);
  REQUIRE(hs[0].measurements.count("tilt") == 1);
  CHECK(hs[0].measurements.at("tilt") == Approx(40 * M_PI / 180).margin(0.03));

  // A third of a circle: no rim, its circle unbounded.
  SceneBuilder a;
  a.polyline(rimArc(0.12, 0, 2 * M_PI / 3, 0.015), 0.02);
  hs = f.run(a.scan);
  REQUIRE(hs.size() == 1);
  CHECK_FALSE(hs[0].accepted());
  CHECK(std::regex_search(hs[0].rejection,
                          std::regex("^no rim: it runs round only 1[2-4]0\\.0 deg of its circle's "
                                     "centre \\(a rim at least 180\\.0 deg\\)$")));

  // A rim the segmentation cut in two touching pieces of 144 deg each: one rim of both.
  SceneBuilder h;
  const int front = h.polyline(rimArc(0.12, 0, 0.8 * M_PI, 0.015), 0.02);
  const int back = h.polyline(rimArc(0.12, 0.82 * M_PI, 1.6 * M_PI, 0.015), 0.02);
  hs = f.run(h.scan);
  const Hypothesis* both = find(hs, {front, back});
  REQUIRE(both != nullptr);
  CHECK(both->accepted());
  CHECK(both->measurements.at("area") == Approx(M_PI * 0.12 * 0.12).epsilon(0.05));
  REQUIRE(find(hs, {front}) != nullptr);
  CHECK_FALSE(find(hs, {front})->accepted());

  // Two halves far apart (two arcs of two dishes) are no rim together.
  SceneBuilder apart;
  const int left = apart.polyline(rimArc(0.12, 0, 0.8 * M_PI, 0.015), 0.02);
  const int right = apart.polyline(rimArc(0.12, 0.82 * M_PI, 1.6 * M_PI, 0.015, 0.5), 0.02);
  hs = f.run(apart.scan);
  CHECK(find(hs, {left, right}) == nullptr);

  // A bent strip lying on the floor, an L of two 0.3 m legs, 8 cm wide: a band as wide as
  // its circle's radius, no rim.
  SceneBuilder l;
  l.polyline({{0, 0, 0.015}, {0.3, 0, 0.015}, {0.3, 0.3, 0.015}}, 0.08);
  hs = f.run(l.scan);
  REQUIRE(hs.size() == 1);
  CHECK_FALSE(hs[0].accepted());
  CHECK(std::regex_search(hs[0].rejection, std::regex("^no rim: ")));
}
