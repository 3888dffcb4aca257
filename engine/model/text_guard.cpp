#include "engine/model/text_guard.h"

#include <cstdio>

namespace fclass {

namespace {

/// Length of the UTF-8 sequence starting at text[i], or 0 when invalid.
size_t utf8Length(const std::string& text, size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  size_t n = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0 && c >= 0xC2)
    n = 2;
  else if ((c & 0xF0) == 0xE0)
    n = 3;
  else if ((c & 0xF8) == 0xF0 && c <= 0xF4)
    n = 4;
  else
    return 0;
  if (i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 0;
  return n;
}

}  // namespace

std::vector<Diagnostic> checkYamlText(const std::string& file, const std::string& text,
                                      const TextLimits& limits) {
  std::vector<Diagnostic> out;
  if (text.size() > limits.max_bytes) {
    out.push_back({{file, 0, 0},
                   "",
                   "file is " + std::to_string(text.size()) +
                       " bytes; model files are limited to " + std::to_string(limits.max_bytes) +
                       " bytes"});
    return out;
  }
  // Bytes: NUL and invalid UTF-8 mean this is not a text file.
  int line = 1, column = 1;
  for (size_t i = 0; i < text.size();) {
    const size_t n = text[i] == '\0' ? 0 : utf8Length(text, i);
    if (n == 0) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "not a UTF-8 text file (byte 0x%02x)",
                    static_cast<unsigned char>(text[i]));
      out.push_back({{file, line, column}, "", buf});
      return out;
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
  // Tabs in indentation, and nesting depth: flow brackets outside quotes and comments,
  // plus block levels counted from distinct indentation widths.
  line = 1;
  int flow_depth = 0;
  std::vector<size_t> indents;  // stack of block indentation widths
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string row = text.substr(pos, end - pos);
    size_t indent = 0;
    while (indent < row.size() && row[indent] == ' ') ++indent;
    if (indent < row.size() && row[indent] == '\t') {
      out.push_back({{file, line, static_cast<int>(indent) + 1},
                     "",
                     "tab character in indentation; YAML indents with spaces"});
      return out;
    }
    const bool blank = indent == row.size() || row[indent] == '#';
    if (!blank && flow_depth == 0) {
      while (!indents.empty() && indents.back() > indent) indents.pop_back();
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
    }
    char quote = 0;
    for (size_t k = indent; k < row.size(); ++k) {
      const char c = row[k];
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '\'' || c == '"')
        quote = c;
      else if (c == '#' && (k == 0 || row[k - 1] == ' '))
        break;
      else if (c == '[' || c == '{')
        ++flow_depth;
      else if ((c == ']' || c == '}') && flow_depth > 0)
        --flow_depth;
      const int depth = flow_depth + static_cast<int>(indents.size());
      if (depth > limits.max_nesting_depth) {
        out.push_back(
            {{file, line, static_cast<int>(k) + 1},
             "",
             "nesting deeper than " + std::to_string(limits.max_nesting_depth) + " levels"});
        return out;
      }
    }
    if (end == text.size()) break;
    pos = end + 1;
    ++line;
  }
  return out;
}

}  // namespace fclass
