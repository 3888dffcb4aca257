// How a fuzzer input becomes model files: shared by the fuzz target and the test that
// replays its regression inputs, so that both load exactly the same files.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fclass::fuzz {

/// Splits `input` at NUL bytes into at most three files named fuzz_0.yaml … fuzz_2.yaml
/// (NUL cannot occur in a valid model file, so no file content is lost to the split;
/// bytes after the second NUL, NULs included, stay in the last file).
inline std::vector<std::pair<std::string, std::string>> splitInput(const std::string& input) {
  std::vector<std::pair<std::string, std::string>> files;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t nul = i < 2 ? input.find('\0', start) : std::string::npos;
    const size_t end = nul == std::string::npos ? input.size() : nul;
    files.emplace_back("fuzz_" + std::to_string(i) + ".yaml", input.substr(start, end - start));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  return files;
}

}  // namespace fclass::fuzz
