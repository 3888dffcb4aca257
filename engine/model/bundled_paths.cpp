#include "engine/model/bundled_paths.h"

#include <cstdlib>
#include <filesystem>

namespace fclass {

std::string bundledDataDir() {
  if (const char* env = std::getenv("FCLASS_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  if (std::filesystem::is_directory(std::string(FCLASS_SOURCE_DATA_DIR) + "/classes.d", ec))
    return FCLASS_SOURCE_DATA_DIR;
  return FCLASS_INSTALL_DATA_DIR;
}

std::string bundledClassesDir() { return bundledDataDir() + "/classes.d"; }
std::string bundledPatternsDir() { return bundledDataDir() + "/design_patterns"; }
std::string bundledSchemasDir() { return bundledDataDir() + "/schemas"; }

}  // namespace fclass
