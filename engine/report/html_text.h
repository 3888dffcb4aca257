// Text for HTML pages: escaping and element ids.
#pragma once

#include <string>

namespace fclass {

/// `text` with &, <, > and " replaced by entities: safe in element content and in
/// double-quoted attribute values.
std::string htmlEscape(const std::string& text);

/// `text` with every character but ASCII letters, digits and those in `also_kept`
/// replaced by '_'.
std::string keepingSafeChars(const std::string& text, const std::string& also_kept);

/// `text` with every character but ASCII letters, digits, '_' and '-' replaced by '_':
/// usable in an element id and in a URL fragment without escaping.
std::string htmlIdSafe(const std::string& text);

}  // namespace fclass
