// End-to-end tests of `fclass-check` and `fclass check`: the built programs, run from the
// repository root like ctest runs them, with stdout and stderr captured to files.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Run {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A folder of this test process (tests may run in parallel).
fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("fclass_test_cli_check_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

/// Runs `program ARGS` (ARGS is shell text) from the repository root.
Run run(const std::string& program, const std::string& args) {
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string cmd = "cd '" + std::string(FCLASS_SOURCE_DIR) + "' && '" + program + "' " +
                          args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

const std::string kCheck = std::string(FCLASS_BINARY_DIR) + "/tools/fclass-check";
const std::string kFclass = std::string(FCLASS_BINARY_DIR) + "/tools/fclass";

Run check(const std::string& args) { return run(kCheck, args); }

size_t yamlFiles(const std::string& folder) {
  size_t n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(FCLASS_SOURCE_DIR) / folder))
    n += e.path().extension() == ".yaml" ? 1 : 0;
  return n;
}

std::string bundledSummary() {
  return "fclass-check: " + std::to_string(yamlFiles("classes.d")) + " classes and " +
         std::to_string(yamlFiles("design_patterns")) + " design-pattern sets are valid\n";
}

const std::string kBroken = "tests/data/model/broken/";

}  // namespace

TEST_CASE("fclass-check passes the bundled files, by default and when named") {
  const Run plain = check("");
  CHECK(plain.exit_code == 0);
  CHECK(plain.out == bundledSummary());
  CHECK(plain.err.empty());

  const Run named = check("classes.d design_patterns");
  CHECK(named.exit_code == 0);
  CHECK(named.out == bundledSummary());
  CHECK(named.err.empty());

  const Run quiet = check("--quiet");
  CHECK(quiet.exit_code == 0);
  CHECK(quiet.out.empty());
}

TEST_CASE("fclass-check rejects a broken file with exit 2 and one line per problem") {
  const std::string f = kBroken + "10_sigma_not_positive.yaml";
  const Run r = check(f);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == f + ":9:41: parts.seat.params.tilt.gaussian.sigma: sigma must be > 0, got 0\n" +
                     f +
                     ":10:44: parts.seat.params.area.gaussian.sigma: sigma must be > 0, got "
                     "-0.06\n"
                     "fclass-check: 2 problems found\n");
}

TEST_CASE("fclass-check reports every problem of every file it is given") {
  const std::string a = kBroken + "13_prior_out_of_range.yaml";
  const std::string b = kBroken + "15_pattern_priors_sum.yaml";
  const std::string c = kBroken + "38_binary_garbage.yaml";
  const Run r = check(a + " " + b + " " + c);
  CHECK(r.exit_code == 2);
  // Given a pattern file, the class files are checked against the given patterns only
  // (the bundled ones are used when no pattern file is given at all).
  CHECK(r.err ==
        a + ":4:8: prior: must be within [0, 1], got 1.5\n" + a +
            ":6:3: parts.seat.recognizer: part 'seat' uses recognizer 'placeable', but "
            "no design-pattern file for 'placeable' was loaded\n" +
            a + ":6:52: parts.seat.p_given_not_class: must be within [0, 1], got -0.2\n" + b +
            ":4:1: patterns: the priors of the patterns of 'handle' sum to 0.9; they must "
            "sum to 1 (within 1e-6)\n" +
            c + ":2:8: not a UTF-8 text file (byte 0x00)\n" + "fclass-check: 5 problems found\n");
}

TEST_CASE("fclass-check reads the YAML files of a folder as one set") {
  const std::string dir = kBroken + "16_duplicate_class";
  const Run r = check(dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err == dir + "/b_stool.yaml:3:8: class: class 'stool' is also defined at " + dir +
                     "/a_stool.yaml:3:8\nfclass-check: 1 problem found\n");
}

TEST_CASE("fclass-check names a path that does not exist") {
  const Run r = check("classes.d no/such/file.yaml");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "no/such/file.yaml: no such file or folder\nfclass-check: 1 problem found\n");
}

TEST_CASE("fclass-check refuses a 50 MB file quickly, by its size") {
  const fs::path huge = scratch() / "huge.yaml";
  {
    std::ofstream out(huge, std::ios::binary);
    const std::string line(1023, '#');
    for (int i = 0; i < 50 * 1024; ++i) out << line << '\n';
  }
  REQUIRE(fs::file_size(huge) == 52428800u);
  const auto start = std::chrono::steady_clock::now();
  const Run r = check("'" + huge.string() + "'");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::remove(huge);
  CHECK(r.exit_code == 2);
  CHECK(r.err == huge.string() +
                     ": file is 52428800 bytes; model files are limited to 1048576 bytes\n"
                     "fclass-check: 1 problem found\n");
  CHECK(seconds < 10.0);  // generous: the file is never read, only its size
}

TEST_CASE("fclass-check --dump-schema prints the checked-in schemas") {
  for (const std::string kind : {"class", "design_pattern"}) {
    const Run r = check("--dump-schema " + kind);
    INFO(kind);
    CHECK(r.exit_code == 0);
    CHECK(r.out == readFile(fs::path(FCLASS_SOURCE_DIR) / "schemas" / (kind + ".schema.json")));
  }
  const Run bad = check("--dump-schema chair");
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err == "fclass-check: --dump-schema: chair not in {class,design_pattern}\n");
}

TEST_CASE("fclass check behaves as fclass-check") {
  const std::string args[] = {
      "",
      "classes.d design_patterns",
      kBroken + "13_prior_out_of_range.yaml " + kBroken + "36_unclosed_bracket.yaml",
      kBroken + "34_duplicate_pattern_set",
      "no/such/file.yaml",
      "--dump-schema class",
  };
  for (const std::string& a : args) {
    INFO("arguments: " << a);
    const Run standalone = check(a);
    const Run sub = run(kFclass, "check " + a);
    CHECK(sub.exit_code == standalone.exit_code);
    CHECK(sub.out == standalone.out);
    CHECK(sub.err == standalone.err);
  }
  CHECK(check(kBroken + "36_unclosed_bracket.yaml").err ==
        kBroken +
            "36_unclosed_bracket.yaml:6:9: invalid YAML: '{' is never closed by '}' (the parser "
            "gave up at line 7, column 10)\nfclass-check: 1 problem found\n");
}
