// tools/range_experiment.sh, furniture seen from several distances, on a short run.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "tests/cli/run_fclass.h"

namespace fs = std::filesystem;

TEST_CASE("the range experiment prints a row per recipe and a total per distance") {
  const fs::path d =
      fs::temp_directory_path() / ("fclass_test_range_experiment_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto r = fclass::test::runCommand(
      "FCLASS=" + std::string(FCLASS_BINARY_DIR) +
      "/tools/fclass DISTANCES='1.5 3.5' COUNT=2 RECIPES='chair_four_legs table' " +
      std::string(FCLASS_SOURCE_DIR) + "/tools/range_experiment.sh " + d.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // Four-legged chairs and tables are recognized at both ranges (range_experiment.sh's
  // table in the README: 10/10 and 8-10/10 of each).
  CHECK(r.out ==
        "recipe | 1.5 m | 3.5 m\n"
        "--- | --- | ---\n"
        "chair_four_legs | 2/2 | 2/2\n"
        "table | 2/2 | 2/2\n"
        "all | 4/4 (100 %) | 4/4 (100 %)\n");
  CHECK(fs::exists(d / "3.5" / "table_001.pcd"));
  fs::remove_all(d);
}
