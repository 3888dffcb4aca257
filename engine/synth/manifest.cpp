#include "engine/synth/manifest.h"

#include <fstream>

#include "engine/core/error.h"

namespace fclass::synth {

std::string csvField(const std::string& value, bool always_quote) {
  const bool quote = always_quote || value.find_first_of(",\"\n\r") != std::string::npos;
  if (!quote) return value;
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string manifestText(const std::vector<ManifestRow>& rows) {
  std::string out = "file,category,expected,handle_visible,units,up,source,notes\n";
  for (const ManifestRow& r : rows) {
    out += csvField(r.file) + "," + csvField(r.category) + "," + csvField(r.expected) + "," +
           csvField(r.handle_visible) + "," + csvField(r.units) + "," + csvField(r.up) + "," +
           csvField(r.source) + "," + csvField(r.notes, true) + "\n";
  }
  return out;
}

void writeManifest(const std::vector<ManifestRow>& rows, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot create manifest");
  out << manifestText(rows);
  if (!out.flush()) throw InputError(path + ": cannot write manifest");
}

}  // namespace fclass::synth
