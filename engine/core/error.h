// Error types shared by every engine module.
//
// Two channels (DESIGN.md): exceptions carrying source locations at load time, plain
// result values in the search loop. Everything here is for the first channel.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace fclass {

/// A position in a text file. `line` and `column` are 1-based; 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:column", or just "file" when the position is unknown.
  std::string str() const;
};

/// One problem found while reading user input, in the form
/// `file:line:column: key.path: message` (key path omitted when empty).
struct Diagnostic {
  SourceLocation where;
  std::string key_path;
  std::string message;

  std::string str() const;
};

/// Invalid user input (an unreadable scan, invalid YAML, bad options). The command line
/// turns it into exit code 2 with one line per diagnostic on stderr.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(const std::string& message);
  InputError(SourceLocation where, const std::string& message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A feature that is declared but whose implementation is not in this build.
class NotImplementedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fclass
