#include "tools/fclass/json_lines.h"

#include <fstream>

#include "engine/core/error.h"

namespace fclass::cli {

std::vector<nlohmann::json> readJsonLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot read");
  std::vector<nlohmann::json> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (text.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("file") || !j["file"].is_string())
      throw InputError(SourceLocation{path, number, 0},
                       "not a JSON object with a \"file\" (a line of fclass batch --out)");
    lines.push_back(std::move(j));
  }
  return lines;
}

}  // namespace fclass::cli
