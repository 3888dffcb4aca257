// Checks on raw file text done before a YAML parser sees it, so that binary garbage,
// huge files, tabs and pathological nesting give a clear message, never a crash.
#pragma once

#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fclass {

struct TextLimits {
  size_t max_bytes = 1 << 20;  ///< larger files are refused
  int max_nesting_depth = 64;  ///< flow ([ {) plus block (indentation) nesting levels
};

/// Problems that make `text` unfit for YAML parsing: too large, NUL bytes or invalid
/// UTF-8 (not a text file), a tab in indentation, nesting deeper than the limit.
/// Positions are 1-based line:column. Empty when the text may be parsed.
std::vector<Diagnostic> checkYamlText(const std::string& file, const std::string& text,
                                      const TextLimits& limits);

}  // namespace fclass
