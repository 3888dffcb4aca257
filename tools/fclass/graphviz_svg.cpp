#include "tools/fclass/graphviz_svg.h"

#include <unistd.h>

#include <cstdlib>
#include <sstream>

namespace fclass::cli {

namespace {

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool graphvizAvailable() {
  static const bool available = [] {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':'))
      if (!dir.empty() && ::access((dir + "/dot").c_str(), X_OK) == 0) return true;
    return false;
  }();
  return available;
}

bool dotFileToSvg(const std::string& dot_file, const std::string& svg_file) {
  const std::string command =
      "dot -Tsvg " + shellQuoted(dot_file) + " -o " + shellQuoted(svg_file) + " 2>/dev/null";
  return std::system(command.c_str()) == 0;
}

}  // namespace fclass::cli
