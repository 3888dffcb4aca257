// Drawing Graphviz DOT as SVG with the `dot` program, when it is installed (Debian
// `graphviz`; optional: callers fall back to text without it).
#pragma once

#include <string>

namespace fclass::cli {

/// Whether an executable `dot` is on PATH (looked up once).
bool graphvizAvailable();

/// Runs `dot -Tsvg DOT_FILE -o SVG_FILE`; true when it succeeded.
bool dotFileToSvg(const std::string& dot_file, const std::string& svg_file);

}  // namespace fclass::cli
