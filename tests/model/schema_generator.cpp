#include "engine/model/schema_generator.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/recognizers/builtin_catalog.h"

namespace {
std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("the checked-in schemas are what the generator prints") {
  for (const std::string& name : fclass::schemaFileNames()) {
    INFO(name << ": regenerate with `fclass-check --write-schemas schemas`");
    const std::string checked_in = readFile(std::string(FCLASS_SOURCE_DIR) + "/schemas/" + name);
    CHECK(checked_in == fclass::schemaText(name, fclass::builtinCatalog()));
  }
}

TEST_CASE("the class schema constrains each recognizer's parameters") {
  const auto schema = nlohmann::json::parse(fclass::classFileSchema(fclass::builtinCatalog()));
  const auto& seat_params = schema["definitions"]["recognizer_params_placeable"];
  CHECK(seat_params["additionalProperties"] == false);
  CHECK(seat_params["properties"].contains("clearance_above"));
  CHECK(seat_params["properties"]["area"]["allOf"][0]["$ref"] == "#/definitions/distribution_area");
  const auto& area_units = schema["definitions"]["quantity_area"]["properties"]["units"]["enum"];
  CHECK(area_units == nlohmann::json::array({"m2", "cm2", "mm2"}));
  CHECK(schema["properties"]["parts"]["additionalProperties"]["$ref"] == "#/definitions/part");
}

TEST_CASE("the design-pattern schema lists realizations per generic part") {
  const auto schema =
      nlohmann::json::parse(fclass::designPatternFileSchema(fclass::builtinCatalog()));
  CHECK(schema["definitions"]["pattern_support_to_ground"]["properties"]["realization"]["enum"] ==
        nlohmann::json::array({"legs", "leg_with_base", "blob", "body"}));
  CHECK(schema["definitions"]["realization_params_support_to_ground_legs"]["properties"]["count"]
              ["maximum"] == 12);
}
