#include "engine/report/html_text.h"

#include <cctype>

namespace fclass {

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string keepingSafeChars(const std::string& text, const std::string& also_kept) {
  std::string out = text;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && also_kept.find(c) == std::string::npos)
      c = '_';
  return out;
}

std::string htmlIdSafe(const std::string& text) { return keepingSafeChars(text, "_-"); }

}  // namespace fclass
