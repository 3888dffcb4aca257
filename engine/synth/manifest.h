// The manifest.csv written beside generated scans (the format of the shared data sets).
#pragma once

#include <string>
#include <vector>

namespace fclass::synth {

/// One line of manifest.csv: `file,category,expected,handle_visible,units,up,source,notes`.
struct ManifestRow {
  std::string file;            ///< relative to the manifest
  std::string category;        ///< what the object is, e.g. chair_missing_leg
  std::string expected;        ///< what a correct classifier outputs, or "none"
  std::string handle_visible;  ///< yes, no or na
  std::string units = "m";
  std::string up = "ground";
  std::string source;
  std::string notes;
};

/// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or line break,
/// or when `always_quote`.
std::string csvField(const std::string& value, bool always_quote = false);

/// The header line and one line per row, '\n'-terminated; notes are always quoted.
std::string manifestText(const std::vector<ManifestRow>& rows);

/// Writes manifestText(rows) to `path`; throws fclass::InputError if it cannot.
void writeManifest(const std::vector<ManifestRow>& rows, const std::string& path);

}  // namespace fclass::synth
