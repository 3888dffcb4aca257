// Reading manifest.csv files: `file,category,expected,handle_visible,units,up,source,
// notes` (the format of ../shared/data/*/manifest.csv and of `fclass synth`).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace fclass {

/// One data row: every column by header name, plus where it came from.
struct ManifestRow {
  int line = 0;                               ///< 1-based line in the file
  std::map<std::string, std::string> fields;  ///< by column name; missing columns absent

  /// The field, or `fallback` when the column is missing or empty.
  std::string get(const std::string& column, const std::string& fallback = "") const;
};

struct Manifest {
  std::string path;                  ///< the file read
  std::string folder;                ///< its folder: `file` entries are relative to it
  std::vector<std::string> columns;  ///< header names in order
  std::vector<ManifestRow> rows;
};

/// Reads a CSV manifest (RFC 4180 quoting: fields with commas, quotes or line breaks
/// in double quotes, quotes doubled). `required` columns must be in the header.
/// Throws InputError ("file:line:column: …") for a missing file, a missing column, an
/// unterminated quote or a row with more fields than the header.
Manifest readManifest(const std::string& path, const std::vector<std::string>& required);

}  // namespace fclass
