#include "engine/synth/recipe.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "engine/core/error.h"

using namespace fclass::synth;

namespace {

std::string writeRecipe(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_recipe";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> errors(const std::string& path) {
  try {
    loadRecipe(path);
  } catch (const fclass::InputError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.str());
    return out;
  }
  return {};
}

}  // namespace

TEST_CASE("every bundled recipe loads and together they cover all classes and variants") {
  std::set<std::string> categories, expected;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(FCLASS_SOURCE_DIR "/tools/recipes")) {
    if (e.path().extension() != ".yaml") continue;
    INFO(e.path());
    const Recipe r = loadRecipe(e.path().string());
    CHECK(r.name == e.path().stem().string());
    categories.insert(r.category);
    expected.insert(r.expected);
    ++files;
  }
  CHECK(files >= 22);
  CHECK(expected == std::set<std::string>{"airplane", "bag", "bed", "chair", "glass", "hanger",
                                          "mug", "none", "plate", "rolling_pin", "table",
                                          "umbrella"});
  for (const char* c :
       {"chair_missing_leg", "chair_short_legs", "chair_object_on_seat", "mug_handle_blocked",
        "glass_no_aperture", "airplane_no_vertical_stabilizer", "stool", "sofa"}) {
    CHECK(categories.count(c) == 1);
  }
}

TEST_CASE("a recipe's values reach the sampled parameters") {
  const std::string path = writeRecipe("r.yaml",
                                       "format_version: 1\n"
                                       "generator: legged_platform\n"
                                       "category: stool\n"
                                       "expected: chair\n"
                                       "count: 3\n"
                                       "params:\n"
                                       "  top_height: {uniform: [0.6, 0.7]}\n"
                                       "  top_shape: {choice: [round]}\n"
                                       "  back_from_floor: true\n"
                                       "view:\n"
                                       "  sensor: laser\n"
                                       "  fit: 0.8\n");
  const Recipe r = loadRecipe(path);
  CHECK(r.count == 3);
  CHECK(r.sensor == "laser");
  CHECK(r.fit.a == 0.8);
  fclass::Rng rng(1);
  const ParamSet p = sampleParams(r, *generators().find("legged_platform"), rng);
  CHECK(p.number("top_height") >= 0.6);
  CHECK(p.number("top_height") <= 0.7);
  CHECK(p.number("top_width") == 0.45);  // the generator's default
  CHECK(p.text("top_shape") == "round");
  CHECK(p.flag("back_from_floor"));
}

TEST_CASE("every problem of a recipe is reported at once with its position") {
  const std::string path = writeRecipe("bad.yaml",
                                       "format_version: 2\n"
                                       "generator: legged_platform\n"
                                       "category: Chair\n"
                                       "colour: red\n"
                                       "params:\n"
                                       "  seat_hight: 0.4\n"
                                       "  top_shape: oval\n"
                                       "  back_from_floor: maybe\n"
                                       "  top_height: {uniform: [0.5, 0.4]}\n"
                                       "view:\n"
                                       "  sensor: sonar\n"
                                       "  elevation: {uniform: [-10, 20]}\n");
  const auto e = errors(path);
  REQUIRE(e.size() == 10);
  CHECK(e[0] == path + ":4:1: colour: unknown key");
  CHECK(e[1] == path + ":1:1: expected: missing required key");
  CHECK(e[2] == path + ":1:17: format_version: unsupported format version (expected 1)");
  CHECK(e[3] == path + ":3:11: category: must be a lower-case identifier");
  CHECK(e[4].rfind(path + ":6:3: params.seat_hight: unknown parameter of legged_platform (known: "
                          "back_from_floor, back_height,",
                   0) == 0);
  CHECK(e[5] == path + ":7:14: params.top_shape: 'oval' is not one of rect, round");
  CHECK(e[6] == path + ":8:20: params.back_from_floor: expected true or false");
  CHECK(e[7] == path + ":9:25: params.top_height.uniform: lo must not exceed hi");
  CHECK(e[8] == path + ":11:11: view.sensor: unknown sensor 'sonar' (known: kinect, laser)");
  CHECK(e[9] == path + ":12:14: view.elevation: elevation must stay within [0, 89] degrees");
}

TEST_CASE("unknown generators, missing files and broken YAML") {
  const std::string gen =
      writeRecipe("gen.yaml", "format_version: 1\ngenerator: teapot\ncategory: a\nexpected: b\n");
  const auto e = errors(gen);
  REQUIRE(e.size() == 1);
  CHECK(e[0].find(gen + ":2:12: generator: unknown generator 'teapot' (known: canopy_shaft,") == 0);
  CHECK(errors("/nonexistent/r.yaml") ==
        std::vector<std::string>{"/nonexistent/r.yaml: recipe not found"});
  const std::string broken = writeRecipe("broken.yaml", "format_version: [1\n");
  const auto b = errors(broken);
  REQUIRE(b.size() == 1);
  CHECK(b[0].rfind(broken + ":", 0) == 0);
  CHECK(b[0].find("invalid YAML") != std::string::npos);
}
