#include "engine/io/manifest_reader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace fclass {

std::string ManifestRow::get(const std::string& column, const std::string& fallback) const {
  auto it = fields.find(column);
  return it == fields.end() || it->second.empty() ? fallback : it->second;
}

namespace {

/// Splits CSV text into records of fields, tracking the line where each record starts.
struct CsvRecord {
  int line;
  std::vector<std::string> fields;
};

std::vector<CsvRecord> parseCsv(const std::string& path, const std::string& text) {
  std::vector<CsvRecord> out;
  CsvRecord rec{1, {}};
  std::string field;
  bool quoted = false, field_started = false;
  int line = 1, column = 1, quote_line = 0, quote_column = 0;
  auto endField = [&] {
    rec.fields.push_back(field);
    field.clear();
    field_started = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
          ++column;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"' && !field_started) {
      quoted = field_started = true;
      quote_line = line;
      quote_column = column;
    } else if (c == ',') {
      endField();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      endField();
      ++line;  // a record ends with its line
      column = 1;
      if (!(rec.fields.size() == 1 && rec.fields[0].empty())) out.push_back(rec);
      rec = {line, {}};
      continue;
    } else {
      field += c;
      field_started = true;
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  if (quoted)
    throw InputError(SourceLocation{path, quote_line, quote_column}, "unterminated quoted field");
  if (field_started || !rec.fields.empty()) {
    endField();
    out.push_back(rec);
  }
  return out;
}

}  // namespace

Manifest readManifest(const std::string& path, const std::vector<std::string>& required) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open the manifest");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::vector<CsvRecord> records = parseCsv(path, ss.str());
  if (records.empty()) throw InputError(SourceLocation{path, 0, 0}, "empty manifest: no header");
  Manifest m;
  m.path = path;
  m.folder = std::filesystem::path(path).parent_path().string();
  if (m.folder.empty()) m.folder = ".";
  m.columns = records[0].fields;
  for (const std::string& r : required) {
    bool found = false;
    for (const std::string& c : m.columns) found = found || c == r;
    if (!found)
      throw InputError(SourceLocation{path, 1, 1}, "the header has no column '" + r + "'");
  }
  for (size_t k = 1; k < records.size(); ++k) {
    const CsvRecord& rec = records[k];
    if (rec.fields.size() > m.columns.size())
      throw InputError(SourceLocation{path, rec.line, 1},
                       "row has " + std::to_string(rec.fields.size()) + " fields; the header has " +
                           std::to_string(m.columns.size()));
    ManifestRow row;
    row.line = rec.line;
    for (size_t i = 0; i < rec.fields.size(); ++i) row.fields[m.columns[i]] = rec.fields[i];
    m.rows.push_back(std::move(row));
  }
  return m;
}

}  // namespace fclass
