#include "engine/model/model_library.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/model/bundled_paths.h"
#include "engine/recognizers/builtin_catalog.h"

using Catch::Detail::Approx;
namespace fs = std::filesystem;

namespace {

const fclass::Catalog& catalog() { return fclass::builtinCatalog(); }

std::vector<std::string> bundled() {
  return {std::string(FCLASS_SOURCE_DIR) + "/classes.d",
          std::string(FCLASS_SOURCE_DIR) + "/design_patterns"};
}

/// A fresh temporary folder for one test.
fs::path tempDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("fclass_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::vector<std::string> messages(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<fclass::Diagnostic> d;
  fclass::loadModelText(files, catalog(), d);
  std::vector<std::string> out;
  for (const auto& x : d) out.push_back(x.str());
  return out;
}

const char* kMiniPatterns = R"(format_version: 1
generic_part: placeable
patterns:
  single_plate: {realization: single_plate, prior: 1.0}
)";

}  // namespace

TEST_CASE("every bundled class and design-pattern file loads") {
  fclass::ModelLibrary lib = fclass::loadModelLibrary(bundled(), catalog());
  std::vector<std::string> names;
  for (const auto& c : lib.classes) names.push_back(c.id());
  CHECK(names == std::vector<std::string>{"airplane", "bag", "bed", "chair", "chair/bench",
                                          "chair/sofa", "glass", "hanger", "mug", "plate",
                                          "plate/rim", "rolling_pin", "table", "table/low",
                                          "umbrella"});
  CHECK(lib.patterns.size() == 9);
}

TEST_CASE("a class's variant is found by its id, the class name finds the main description") {
  fclass::ModelLibrary lib = fclass::loadModelLibrary(bundled(), catalog());
  const fclass::ClassModel* sofa = lib.findClass("chair/sofa");
  REQUIRE(sofa != nullptr);
  CHECK(sofa->name == "chair");
  CHECK(sofa->variant == "sofa");
  // the seat for several sitters needs its back: the back is what makes it a seat
  REQUIRE(sofa->part("back_support") != nullptr);
  CHECK_FALSE(sofa->part("back_support")->optional);
  CHECK(sofa->part("seat")->params.distribution("length").params[1] == Approx(1.0));
  REQUIRE(lib.findClass("chair") != nullptr);
  CHECK(lib.findClass("chair")->variant.empty());
  CHECK(lib.findClass("chair/nosuch") == nullptr);
  CHECK(sofa->selectedBy({"chair"}));
  CHECK(sofa->selectedBy({"chair/sofa"}));
  CHECK_FALSE(sofa->selectedBy({"table"}));
  CHECK_FALSE(lib.findClass("chair")->selectedBy({"chair/sofa"}));
}

TEST_CASE("the chair file says what the paper says a chair is") {
  fclass::ModelLibrary lib = fclass::loadModelLibrary(bundled(), catalog());
  const fclass::ClassModel* chair = lib.findClass("chair");
  REQUIRE(chair != nullptr);
  CHECK(chair->prior == Approx(0.1));
  REQUIRE(chair->parts.size() == 3);
  CHECK(chair->parts[0].name == "seat");
  CHECK(chair->parts[1].name == "back_support");
  CHECK(chair->parts[1].optional);
  const fclass::PartModel* seat = chair->part("seat");
  CHECK(seat->recognizer == "placeable");
  // Units are converted to SI: 12 deg -> rad, and defaults fill undeclared parameters.
  CHECK(seat->params.distribution("tilt").params[1] == Approx(12 * M_PI / 180));
  CHECK(seat->params.number("clearance_above") == Approx(0.25));
  CHECK(seat->params.number("max_attachment_gap") == Approx(0.03));
  // The design_patterns the file lists, in its order.
  CHECK(seat->design_patterns == std::vector<std::string>{"single_plate", "side_by_side_plates",
                                                          "side_by_side_sticks",
                                                          "level_sub_surface"});
  CHECK(chair->part("support_to_ground")->design_patterns ==
        std::vector<std::string>{"four_legs", "three_legs", "one_leg_with_base", "blob", "body"});
  REQUIRE(chair->relations.size() == 5);
  CHECK(chair->relations[0].relation == "perpendicular");
  // the back rises from the seat: its centre at least 10 cm above the seat's
  CHECK(chair->relations[2].relation == "above");
  CHECK(chair->relations[2].parts == std::vector<std::string>{"back_support", "seat"});
  CHECK(chair->relations[2].params.number("min_height_difference") == Approx(0.1));
  CHECK(chair->relations[0].params.number("tolerance") == Approx(25 * M_PI / 180));
  CHECK(chair->relations[0].p_given_not_class == Approx(0.3));
  REQUIRE(chair->whole_object_tests.size() == 1);
  CHECK(chair->whole_object_tests[0].test == "room_for_sitter");
  // stray returns block about 3 % of the columns over a seat; the sitter's room and its
  // dimensions (ISO 7250 / ANSUR II) fill the rest from the test's defaults
  CHECK(chair->whole_object_tests[0].params.number("max_occupied_fraction") == Approx(0.03));
  CHECK(chair->whole_object_tests[0].params.number("sitter_width") == Approx(0.45));
  const fclass::DesignPatternSet* stg = lib.patternsFor("support_to_ground");
  REQUIRE(stg != nullptr);
  CHECK(stg->find("four_legs")->prior == Approx(0.45));
  CHECK(stg->find("four_legs")->params.number("count") == 4);
  CHECK(stg->find("one_leg_with_base")->params.number("max_centre_offset") == Approx(0.05));
}

TEST_CASE("a new class is a new YAML file: a bench loads with no code change") {
  fs::path dir = tempDir("bench");
  write(dir / "bench.yaml", R"(format_version: 1
class: bench
primary_function: sittability for several people
prior: 0.05
parts:
  seat:
    recognizer: placeable
    design_patterns: [single_plate, side_by_side_sticks]
    params:
      length: {uniform: [1.0, 2.5], units: m}
      width: {uniform: [25, 60], units: cm}
      height_above_ground: {trapezoid: [30, 38, 55, 65], units: cm}
  support_to_ground:
    recognizer: support_to_ground
    design_patterns: [four_legs, blob]
    params:
      height: {uniform: [0.3, 0.65], units: m}
relations:
  - {relation: supports_stably, parts: [support_to_ground, seat]}
cues:
  - {from: seat, give: supported_surface, to: [support_to_ground]}
whole_object_tests:
  - {test: room_for_sitter, parts: [seat]}
)");
  fclass::ModelLibrary lib = fclass::loadModelLibrary(
      {dir.string(), std::string(FCLASS_SOURCE_DIR) + "/design_patterns"}, catalog());
  const fclass::ClassModel* bench = lib.findClass("bench");
  REQUIRE(bench != nullptr);
  const auto& width = bench->part("seat")->params.distribution("width").params;
  REQUIRE(width.size() == 2);
  CHECK(width[0] == Approx(0.25));
  CHECK(width[1] == Approx(0.6));
  CHECK(bench->part("seat")->params.distribution("height_above_ground").kind == "trapezoid");
  CHECK(bench->part("support_to_ground")->design_patterns ==
        std::vector<std::string>{"four_legs", "blob"});
}

TEST_CASE("all problems of all files are reported at once, file by file, in reading order") {
  auto m = messages(
      {{"a.yaml", "format_version: 1\nclass: a\nprior: 2\nparts: {}\n"},
       {"b.yaml", "format_version: 1\nclass: a\nprior: 0.1\nparts:\n  x: {recognizer: leg}\n"},
       {"p.yaml", kMiniPatterns}});
  CHECK(m == std::vector<std::string>{
                 "a.yaml:3:8: prior: must be within [0, 1], got 2",
                 "a.yaml:4:8: parts: a class needs at least one part",
                 "b.yaml:2:8: class: class 'a' is also defined at a.yaml:2:8",
                 "b.yaml:5:3: parts.x.recognizer: part 'x' uses recognizer 'leg', but no "
                 "design-pattern file for 'leg' was loaded",
             });
}

TEST_CASE("classes whose components are not implemented cannot run") {
  fclass::ModelLibrary lib = fclass::loadModelLibrary(bundled(), catalog());
  fclass::Catalog unbuilt = catalog();
  std::vector<fclass::Diagnostic> d =
      fclass::unimplementedComponents(*lib.findClass("mug"), unbuilt);
  bool all_implemented = true;
  for (const auto& id : {"container", "handle"})
    all_implemented = all_implemented && unbuilt.recognizers.find(id)->implemented;
  if (!all_implemented) {
    REQUIRE_FALSE(d.empty());
    CHECK(d[0].message.find(
              "is declared but not implemented in this build; class 'mug' cannot run") !=
          std::string::npos);
  }
  // Marking everything implemented removes every problem.
  for (auto kind : {fclass::ComponentKind::kRecognizer, fclass::ComponentKind::kRelation,
                    fclass::ComponentKind::kWholeObjectTest}) {
    fclass::Registry<fclass::ComponentSpec> copy;
    for (const auto& [id, spec] : unbuilt.of(kind)) {
      fclass::ComponentSpec s = spec;
      s.implemented = true;
      copy.add(id, s);
    }
    unbuilt.of(kind) = copy;
  }
  CHECK(fclass::unimplementedComponents(*lib.findClass("mug"), unbuilt).empty());
}

TEST_CASE("the bundled data folder is found from the build") {
  CHECK(fs::exists(fclass::bundledClassesDir() + "/chair.yaml"));
  CHECK(fs::exists(fclass::bundledPatternsDir() + "/support_to_ground.yaml"));
}
