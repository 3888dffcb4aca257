// fclass hands `scan` and `synth` to fclass-scanner (tools/fclass/scanner_commands.h).
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/cli/run_fclass.h"

using fclass::test::readFile;
using fclass::test::runFclass;

TEST_CASE("fclass lists scan and synth and hands their arguments to the scanner helper") {
  const auto help = runFclass("--help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("  scan                        Scan a mesh file standing on a floor with a "
                      "virtual range sensor; write a PCD\n") != std::string::npos);
  CHECK(help.out.find("  synth                       Generate scans of procedural objects") !=
        std::string::npos);
  // --help after the command is the helper's: the real options, under fclass's name.
  const auto scan_help = runFclass("scan --help");
  CHECK(scan_help.exit_code == 0);
  CHECK(scan_help.out.find("tools/fclass scan [OPTIONS] MESH") != std::string::npos);
  CHECK(scan_help.out.find("--sensor-field") != std::string::npos);
  // The helper's errors and exit codes are fclass's.
  const auto missing = runFclass("synth");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err == "fclass: --out is required\n");
}

TEST_CASE("fclass without fclass-scanner beside it says so on one line and exits 1") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fclass_test_cli_lone_fclass";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(fs::path(FCLASS_BINARY_DIR) / "tools" / "fclass", dir / "fclass");
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const int status = std::system(
      ((dir / "fclass").string() + " scan box.obj --out box.pcd >" + out + " 2>" + err).c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK(readFile(out).empty());
  CHECK(readFile(err) == "fclass: internal error: the scan command runs " +
                             (dir / "fclass-scanner").string() +
                             ", which failed to start: No such file or directory\n");
  fs::remove_all(dir);
}

TEST_CASE("fclass itself does not load Embree or Assimp, fclass-scanner does") {
  // The shared libraries a program needs are named in its dynamic string table.
  const std::string fclass = readFile(std::string(FCLASS_BINARY_DIR) + "/tools/fclass");
  const std::string helper = readFile(std::string(FCLASS_BINARY_DIR) + "/tools/fclass-scanner");
  REQUIRE(fclass.find("libyaml-cpp.so") != std::string::npos);
  CHECK(fclass.find("libembree") == std::string::npos);
  CHECK(fclass.find("libassimp") == std::string::npos);
  CHECK(helper.find("libembree") != std::string::npos);
  CHECK(helper.find("libassimp") != std::string::npos);
}
