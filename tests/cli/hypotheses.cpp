// End-to-end tests of `fclass hypotheses` on a rendered mug with a visible handle.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_fclass.h"

namespace {
const std::string kMug = std::string(FCLASS_SOURCE_DIR) + "/../shared/data/cad/mug_coffee_v1.pcd";
}

TEST_CASE("fclass hypotheses: JSON per part, best first") {
  const fclass::test::RunResult r =
      fclass::test::runFclass("hypotheses " + kMug + " --class mug --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["class"] == "mug");
  REQUIRE(j["parts"].contains("container"));
  REQUIRE(j["parts"].contains("handle"));
  const nlohmann::json& handles = j["parts"]["handle"];
  REQUIRE(!handles.empty());
  CHECK(handles[0]["pattern"] == "two_sided");
  CHECK(handles[0]["grade"].get<double>() > 0.5);
  CHECK(handles[0]["primitives"].size() == 1);
  for (size_t i = 1; i < handles.size(); ++i)
    CHECK(handles[i]["grade"].get<double>() <= handles[i - 1]["grade"].get<double>());
  const nlohmann::json& containers = j["parts"]["container"];
  REQUIRE(!containers.empty());
  CHECK(containers[0]["grade"].get<double>() > 0.5);
  // without --verbose only accepted hypotheses, with no reasons
  for (const auto& h : handles) CHECK_FALSE(h.contains("rejection"));
}

TEST_CASE("fclass hypotheses: --verbose lists rejected hypotheses with their reasons") {
  const fclass::test::RunResult r =
      fclass::test::runFclass("hypotheses " + kMug + " --class mug --json --verbose");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  int rejected = 0;
  for (const auto& h : j["parts"]["handle"]) {
    CHECK(h.contains("measurements"));
    if (h.contains("rejection")) {
      ++rejected;
      CHECK(h["grade"].get<double>() == 0.0);
      CHECK(!h["rejection"].get<std::string>().empty());
    }
  }
  CHECK(rejected > 0);
}

TEST_CASE("fclass hypotheses: an unknown class or a missing scan exits 2 with one line") {
  fclass::test::RunResult r = fclass::test::runFclass("hypotheses " + kMug + " --class nosuch");
  CHECK(r.exit_code == 2);
  CHECK(
      r.err ==
      "fclass: unknown class 'nosuch' (known: airplane, bag, bed, chair, chair/bench, chair/sofa, "
      "glass, "
      "hanger, mug, "
      "plate, plate/rim, rolling_pin, table, table/low, umbrella)\n");
  r = fclass::test::runFclass("hypotheses /nonexistent.pcd --class mug");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "fclass: /nonexistent.pcd: no such file\n");
  r = fclass::test::runFclass("hypotheses " + kMug);
  CHECK(r.exit_code == 2);
}

TEST_CASE("fclass hypotheses --stride: the handle of a Kinect mug at stride 2, none at 3") {
  const std::string mug = std::string(FCLASS_SOURCE_DIR) + "/../shared/data/real/pcl/tsm_mug.pcd";
  const auto two = fclass::test::runFclass("hypotheses " + mug + " --class mug --json --stride 2");
  const auto three =
      fclass::test::runFclass("hypotheses " + mug + " --class mug --json --stride 3");
  REQUIRE(two.exit_code == 0);
  REQUIRE(three.exit_code == 0);
  const nlohmann::json j2 = nlohmann::json::parse(two.out), j3 = nlohmann::json::parse(three.out);
  REQUIRE(j2["parts"]["handle"].size() == 1);
  CHECK(j2["parts"]["handle"][0]["pattern"] == "two_sided");
  CHECK(j2["parts"]["handle"][0]["grade"] == 0.947);
  CHECK(j3["parts"]["handle"].empty());
  CHECK(j3["parts"]["container"].size() == 1);
}

TEST_CASE("fclass hypotheses: --class name/variant inspects that description, name the main one") {
  const std::string sofa =
      std::string(FCLASS_SOURCE_DIR) + "/../shared/data/cad2/sofa_sc_leather_sofa.pcd";
  fclass::test::RunResult r =
      fclass::test::runFclass("hypotheses " + sofa + " --class chair/sofa --json");
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["class"] == "chair");
  CHECK(j["variant"] == "sofa");
  // the seat for several sitters: the 1.47 m cushion part, nearly at full grade
  REQUIRE(!j["parts"]["seat"].empty());
  CHECK(j["parts"]["seat"][0]["primitives"] == nlohmann::json::array({3}));
  CHECK(j["parts"]["seat"][0]["grade"].get<double>() > 0.99);
  r = fclass::test::runFclass("hypotheses " + sofa + " --class chair --json");
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK_FALSE(j.contains("variant"));
  // one sitter's seat: that cushion is too long for it
  for (const auto& h : j["parts"]["seat"]) CHECK(h["primitives"] != nlohmann::json::array({3}));
}

TEST_CASE(
    "fclass hypotheses --given: the parts a given part's cues reach are proposed under them") {
  const fclass::test::RunResult plain =
      fclass::test::runFclass("hypotheses " + kMug + " --class mug");
  const fclass::test::RunResult given = fclass::test::runFclass(
      "hypotheses " + kMug + " --class mug --verbose --given container=1,0");
  REQUIRE(plain.exit_code == 0);
  REQUIRE(given.exit_code == 0);
  // Without a cue every handle candidate is tried; with the container's attachment only
  // the parts touching it, and the line says which cue the handle got from where.
  CHECK(plain.out.find("handle (handle): 1 hypotheses, 3 rejected, n_h estimate 4\n") !=
        std::string::npos);
  CHECK(given.out.find("container (container): 1 hypotheses, 0 rejected, n_h estimate 1, given "
                       "[0,1]\n") != std::string::npos);
  CHECK(given.out.find("handle (handle): 1 hypotheses, 1 rejected, n_h estimate 2; cues: "
                       "attachment from container\n  [2]          two_sided              0.966\n  "
                       "[2]          one_sided              0.000  rejected: attached at both "
                       "ends\n") != std::string::npos);
  const fclass::test::RunResult json =
      fclass::test::runFclass("hypotheses " + kMug + " --class mug --json --given container=0,1");
  REQUIRE(json.exit_code == 0);
  CHECK(nlohmann::json::parse(json.out)["given"]["container"] == nlohmann::json::array({0, 1}));
}

TEST_CASE("fclass hypotheses --given: a part or parts that cannot be given exit 2 with one line") {
  fclass::test::RunResult r =
      fclass::test::runFclass("hypotheses " + kMug + " --class mug --given handle=0");
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "fclass: --given handle=0: no accepted hypothesis of these parts (two_sided rejected: its "
        "middle lies on the attachment)\n");
  r = fclass::test::runFclass("hypotheses " + kMug + " --class mug --given cup=0");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "fclass: --given cup=0: mug has no part 'cup' (its parts: container, handle)\n");
  r = fclass::test::runFclass("hypotheses " + kMug + " --class mug --given container=x");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "fclass: --given container=x: expected PART=ID[,ID...]\n");
  r = fclass::test::runFclass("hypotheses " + kMug +
                              " --class mug --given container=0,1 --given container=0,1");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "fclass: --given container=0,1: part 'container' is given twice\n");
}

TEST_CASE("a plate whose well the floor plane took is a plate by its rim (plate/rim)") {
  const std::string data = std::string(FCLASS_SOURCE_DIR) + "/../shared/data/";
  // A 0.2 m plate seen from 0.2 m: its well lies within the floor's noise, the scan keeps
  // its rim, one bent stick.
  fclass::test::RunResult r =
      fclass::test::runFclass("classify " + data + "cad/plate_round.pcd --json --no-timing");
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["classification"] == "plate");
  CHECK(j["variant"] == "rim");
  for (const auto& c : j["classes"])
    if (c["class"] == "plate" && !c.contains("variant"))
      CHECK(c["reason"] == "surface: no hypothesis");
  // The rim of an oval plate the segmentation cut in two: one rim of both pieces.
  r = fclass::test::runFclass("hypotheses " + data +
                              "cad2/plate_kl_dinner_plate_v3.pcd --class plate/rim --json");
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  REQUIRE(j["parts"]["surface"].size() == 1);
  CHECK(j["parts"]["surface"][0]["primitives"] == nlohmann::json::array({0, 1}));
  CHECK(j["parts"]["surface"][0]["pattern"] == "rim_ring");
  CHECK(j["parts"]["surface"][0]["grade"].get<double>() > 0.9);
}
