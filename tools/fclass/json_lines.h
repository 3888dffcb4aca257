// Reading the JSON lines of `fclass batch --out` back (for --compare and batch-merge).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fclass::cli {

/// Every non-empty line of `path` as a JSON object with at least "file". Throws
/// InputError ("path:line: …") for a missing file or a line that is not such an object.
std::vector<nlohmann::json> readJsonLines(const std::string& path);

}  // namespace fclass::cli
