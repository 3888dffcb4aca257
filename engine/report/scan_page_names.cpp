#include "engine/report/scan_page_names.h"

#include <set>

#include "engine/report/html_text.h"

namespace fclass {

namespace {

std::string withoutLeadingDotComponents(std::string path) {
  for (;;) {
    if (path.rfind("./", 0) == 0) {
      path.erase(0, 2);
    } else if (path.rfind("../", 0) == 0) {
      path.erase(0, 3);
    } else if (path.rfind("/", 0) == 0) {
      path.erase(0, 1);
    } else {
      return path;
    }
  }
}

std::string fileNameSafe(const std::string& path) {
  const std::string out = keepingSafeChars(withoutLeadingDotComponents(path), "._-");
  return out.empty() ? "scan" : out;
}

}  // namespace

std::vector<std::string> scanPageNames(const std::vector<std::string>& manifest_files) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const std::string& file : manifest_files) {
    const std::string base = fileNameSafe(file);
    std::string name = base;
    for (int k = 2; taken.count(name); ++k) name = base + "-" + std::to_string(k);
    taken.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace fclass
