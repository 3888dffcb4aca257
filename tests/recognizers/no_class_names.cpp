// Rule 1 of DESIGN.md: the engine contains no class name. Classes are YAML files.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {
/// The code of a C++ file without comments (string literals kept: they are logic).
std::string stripComments(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 1;
    } else {
      out += text[i];
    }
  }
  return out;
}
}  // namespace

TEST_CASE("engine/ names no object class outside comments") {
  const std::regex names(
      "\\b(chair|mug|table|airplane|glass|umbrella|hanger|bag|bed|plate_class|"
      "rolling_pin|stool|bench)\\b",
      std::regex::icase);
  std::vector<std::string> offenders;
  size_t files = 0;
  for (const auto& e :
       fs::recursive_directory_iterator(std::string(FCLASS_SOURCE_DIR) + "/engine")) {
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".h") continue;
    ++files;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    std::smatch m;
    const std::string code = stripComments(ss.str());
    if (std::regex_search(code, m, names)) offenders.push_back(e.path().string() + ": " + m.str());
  }
  CHECK(files > 20);
  INFO("class names in engine code");
  CHECK(offenders.empty());
  for (const auto& o : offenders) WARN(o);
}
