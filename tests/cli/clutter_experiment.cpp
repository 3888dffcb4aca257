// tools/clutter_experiment.sh, the paper's clutter experiment, on a short series.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "tests/cli/run_fclass.h"

namespace fs = std::filesystem;

TEST_CASE("the clutter experiment prints a row per step, the fits and the order ratio") {
  const fs::path d =
      fs::temp_directory_path() / ("fclass_test_clutter_experiment_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto r = fclass::test::runCommand(
      "FCLASS=" + std::string(FCLASS_BINARY_DIR) + "/tools/fclass STEPS='0 3 20' COUNT=2 " +
      std::string(FCLASS_SOURCE_DIR) + "/tools/clutter_experiment.sh " + d.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("sticks | right (prob / arb) | parts | expansions prob / arb | recognizer "
                    "calls prob / arb | hypotheses prob / arb | classify ms prob / arb\n",
                    0) == 0);
  // the same two chairs at every step, with as many sticks more as the step adds; a
  // stick leaning on a leg merges with it, and the body below the seat still holds it.
  // "chair" runs its three descriptions: the seats for several sitters (sofa and bench)
  // cost one expansion and one recognizer call each.
  // Clutter sticks that are flat strips or bent are surface candidates too (more
  // hypotheses); with four legs seen no legs hypothesis takes a hidden one. A rear leg
  // continuing the back's post is a part of its own. At 20 one chair is accepted without
  // its back, whose mappings fail, after 4 more expansions.
  CHECK(r.out.find("\n0 | 2/2 / 2/2 | 6 | 6 / 6 | 5 / 5 | 25 / 25 | ") != std::string::npos);
  CHECK(r.out.find("\n3 | 2/2 / 2/2 | 9 | 6 / 6 | 5 / 5 | 33.5 / 33.5 | ") != std::string::npos);
  CHECK(r.out.find("\n20 | 2/2 / 2/2 | 24 | 8 / 8 | 5 / 5 | 50.5 / 50.5 | ") != std::string::npos);
  CHECK(r.out.find("\nexpansions (probabilistic) | ") != std::string::npos);
  CHECK(r.out.find("\nat 20+ sticks, arbitrary / probabilistic: expansions ") != std::string::npos);
  CHECK(fs::exists(d / "20" / "chair_four_legs_001.pcd"));
  CHECK(fs::exists(d / "20" / "arbitrary.jsonl"));
  fs::remove_all(d);
}
