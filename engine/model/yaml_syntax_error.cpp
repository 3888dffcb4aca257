#include "engine/model/yaml_syntax_error.h"

#include <vector>

#include "engine/model/yaml_reader.h"

namespace fclass {

namespace {

struct Opener {
  char bracket;
  int line, column;  // 1-based
};

/// The flow brackets ('[', '{') still open just before `line`:`column` (1-based), found
/// by a light scan that skips comments and quoted text. Used only to point at the likely
/// culprit of an error the parser already reported, so a heuristic is good enough.
std::vector<Opener> openBrackets(const std::string& text, int stop_line, int stop_column) {
  std::vector<Opener> open;
  int line = 1, column = 1;
  char quote = 0;
  char previous = '\n';
  for (size_t i = 0; i < text.size(); ++i) {
    if (line > stop_line || (line == stop_line && column >= stop_column)) break;
    const char c = text[i];
    const bool token_start = previous == '\n' || previous == ' ' || previous == '[' ||
                             previous == '{' || previous == ',' || previous == ':';
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '#' && (previous == ' ' || previous == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if ((c == '\'' || c == '"') && token_start) {
      quote = c;
    } else if ((c == '[' || c == '{') && (token_start || !open.empty())) {
      open.push_back({c, line, column});
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
    previous = c;
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return open;
}

/// The character at 1-based `line`:`column` of `text`, or 0.
char charAt(const std::string& text, int line, int column) {
  int l = 1;
  size_t i = 0;
  while (i < text.size() && l < line)
    if (text[i++] == '\n') ++l;
  const size_t k = i + static_cast<size_t>(column - 1);
  return l == line && column >= 1 && k < text.size() ? text[k] : 0;
}

}  // namespace

Diagnostic yamlSyntaxError(const std::string& file, const std::string& text,
                           const YAML::Exception& error) {
  const bool has_mark = !error.mark.is_null();
  SourceLocation where{file, has_mark ? error.mark.line + 1 : 0,
                       has_mark ? error.mark.column + 1 : 0};
  const std::string& msg = error.msg;
  std::string plain = msg;
  if (msg == YAML::ErrorMsg::END_OF_MAP_FLOW || msg == YAML::ErrorMsg::END_OF_SEQ_FLOW) {
    const bool map = msg == YAML::ErrorMsg::END_OF_MAP_FLOW;
    const char opener = map ? '{' : '[';
    const char closer = map ? '}' : ']';
    plain = std::string("'") + opener + "' is never closed by '" + closer + "'";
    if (has_mark) {
      const std::vector<Opener> open = openBrackets(text, where.line, where.column);
      if (!open.empty() && open.back().bracket == opener) {
        plain += " (the parser gave up at line " + std::to_string(where.line) + ", column " +
                 std::to_string(where.column) + ")";
        where.line = open.back().line;
        where.column = open.back().column;
      }
    }
  } else if (msg == YAML::ErrorMsg::FLOW_END) {
    const char closer = has_mark ? charAt(text, where.line, where.column) : 0;
    const std::vector<Opener> open =
        has_mark ? openBrackets(text, where.line, where.column) : std::vector<Opener>{};
    if ((closer == ']' || closer == '}') && !open.empty())
      plain = std::string("'") + closer + "' does not close the '" + open.back().bracket +
              "' at line " + std::to_string(open.back().line) + ", column " +
              std::to_string(open.back().column);
    else if (closer == ']' || closer == '}')
      plain =
          std::string("'") + closer + "' without a matching '" + (closer == ']' ? '[' : '{') + "'";
    else
      plain = "a closing ']' or '}' without its opening '[' or '{'";
  } else if (msg == YAML::ErrorMsg::END_OF_MAP || msg == YAML::ErrorMsg::END_OF_SEQ) {
    plain = std::string("this line does not fit the indentation of the ") +
            (msg == YAML::ErrorMsg::END_OF_MAP ? "mapping" : "list") +
            " above it (indent each entry of a block by the same number of spaces)";
  } else if (msg == YAML::ErrorMsg::MAP_VALUE) {
    plain = "unexpected ':' here (put each key on its own line; quote text containing ': ')";
  } else if (msg == YAML::ErrorMsg::BLOCK_ENTRY) {
    plain = "a list entry '- ' where none may start (check the indentation)";
  } else if (msg == YAML::ErrorMsg::TAB_IN_INDENTATION) {
    plain = "tab character in indentation; YAML indents with spaces";
  } else if (msg == YAML::ErrorMsg::BAD_FILE) {
    plain = "nesting too deep for the YAML parser";
  } else if (msg == YAML::ErrorMsg::UNKNOWN_ANCHOR) {
    plain = "alias '*' names an anchor '&' that is not defined before it";
  }
  return {where, "", "invalid YAML: " + oneLine(plain)};
}

}  // namespace fclass
