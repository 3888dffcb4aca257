#include "engine/io/ply_reader.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "engine/core/error.h"

namespace fclass {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message, int line = 0) {
  throw InputError(SourceLocation{path, line, line > 0 ? 1 : 0}, message);
}

enum class Format { kAscii, kBinaryLittle, kBinaryBig };

/// Byte size of a PLY scalar type name, 0 if unknown.
int typeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct Property {
  std::string name;
  std::string type;        ///< scalar type, or the item type of a list
  std::string count_type;  ///< list length type; empty for scalars
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

/// A cursor over the data section that reports truncation instead of overrunning.
class Cursor {
 public:
  Cursor(const std::string& path, const std::vector<char>& data, std::size_t pos, Format format,
         int first_line)
      : path_(path), data_(data), pos_(pos), format_(format), line_(first_line) {}

  /// The next scalar of PLY type `type`, as double.
  double next(const std::string& type) {
    if (format_ == Format::kAscii) return nextAscii();
    const int size = typeSize(type);
    if (pos_ + size > data_.size()) fail(path_, "truncated: the data ends inside an element");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, size);
    pos_ += size;
    if (format_ == Format::kBinaryBig)
      for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
    return decode(b, type);
  }
  /// Ascii only: the whole current element must be on one line.
  void endLine() {
    if (format_ != Format::kAscii) return;
    while (pos_ < data_.size() &&
           (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r'))
      ++pos_;
    if (pos_ < data_.size() && data_[pos_] != '\n')
      fail(path_, "extra values at the end of an element line", line_);
    if (pos_ < data_.size()) ++pos_;
    ++line_;
  }
  int line() const { return line_; }

 private:
  double nextAscii() {
    while (pos_ < data_.size() &&
           (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r'))
      ++pos_;
    if (pos_ >= data_.size()) fail(path_, "truncated: fewer values than the header declares");
    if (data_[pos_] == '\n') fail(path_, "too few values on an element line", line_);
    const char* begin = data_.data() + pos_;
    const char* end = data_.data() + data_.size();
    double v = 0;
    auto [ptr, ec] = std::from_chars(begin, end, v);
    if (ec != std::errc()) {
      // from_chars has no "nan"/"inf" with a sign prefix issue; accept them by hand.
      std::string tok;
      const char* q = begin;
      while (q < end && *q != ' ' && *q != '\t' && *q != '\n' && *q != '\r') tok += *q++;
      if (tok == "nan" || tok == "NaN" || tok == "-nan") {
        pos_ += tok.size();
        return std::numeric_limits<double>::quiet_NaN();
      }
      fail(path_, "'" + tok + "' is not a number", line_);
    }
    pos_ = static_cast<std::size_t>(ptr - data_.data());
    return v;
  }
  static double decode(const unsigned char* b, const std::string& t) {
    if (t == "char" || t == "int8") {
      std::int8_t v;
      std::memcpy(&v, b, 1);
      return v;
    }
    if (t == "uchar" || t == "uint8") return b[0];
    if (t == "short" || t == "int16") {
      std::int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    if (t == "ushort" || t == "uint16") {
      std::uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    if (t == "int" || t == "int32") {
      std::int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    if (t == "uint" || t == "uint32") {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    if (t == "float" || t == "float32") {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
    double v;
    std::memcpy(&v, b, 8);
    return v;
  }

  const std::string& path_;
  const std::vector<char>& data_;
  std::size_t pos_;
  Format format_;
  int line_;
};

}  // namespace

Scan readPly(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open for reading");
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
    fail(path, "does not start with 'ply'", 1);
  int line_no = 1;
  Format format = Format::kAscii;
  bool have_format = false;
  std::vector<Element> elements;
  long long grid_cols = -1, grid_rows = -1;
  bool ended = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no > 10000) break;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    std::vector<std::string> tok;
    for (std::string t; ss >> t;) tok.push_back(t);
    if (key == "end_header") {
      ended = true;
      break;
    } else if (key == "format") {
      if (tok.size() != 2 || tok[1] != "1.0") fail(path, "unsupported format line", line_no);
      if (tok[0] == "ascii")
        format = Format::kAscii;
      else if (tok[0] == "binary_little_endian")
        format = Format::kBinaryLittle;
      else if (tok[0] == "binary_big_endian")
        format = Format::kBinaryBig;
      else
        fail(path, "unknown format '" + tok[0] + "'", line_no);
      have_format = true;
    } else if (key == "element") {
      if (tok.size() != 2) fail(path, "element needs a name and a count", line_no);
      Element e;
      e.name = tok[0];
      std::uint64_t count = 0;
      auto [ptr, ec] = std::from_chars(tok[1].data(), tok[1].data() + tok[1].size(), count);
      if (ec != std::errc() || ptr != tok[1].data() + tok[1].size())
        fail(path, "element count '" + tok[1] + "' is not a non-negative integer", line_no);
      e.count = count;
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) fail(path, "property before any element", line_no);
      Property p;
      if (!tok.empty() && tok[0] == "list") {
        if (tok.size() != 4) fail(path, "list property needs two types and a name", line_no);
        p.count_type = tok[1];
        p.type = tok[2];
        p.name = tok[3];
        if (typeSize(p.count_type) == 0 || typeSize(p.type) == 0)
          fail(path, "unknown property type in a list", line_no);
      } else {
        if (tok.size() != 2) fail(path, "property needs a type and a name", line_no);
        p.type = tok[0];
        p.name = tok[1];
        if (typeSize(p.type) == 0) fail(path, "unknown property type '" + p.type + "'", line_no);
      }
      elements.back().properties.push_back(p);
    } else if (key == "obj_info") {
      if (tok.size() == 2 && (tok[0] == "num_cols" || tok[0] == "num_rows")) {
        long long v = -1;
        std::from_chars(tok[1].data(), tok[1].data() + tok[1].size(), v);
        (tok[0] == "num_cols" ? grid_cols : grid_rows) = v;
      }
    } else if (key == "comment" || key.empty()) {
      continue;
    } else {
      fail(path, "unknown PLY header line '" + key + "'", line_no);
    }
  }
  if (!ended) fail(path, "no end_header: not a PLY file or a truncated header");
  if (!have_format) fail(path, "the header has no format line");

  int vertex_element = -1;
  for (size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == "vertex") vertex_element = static_cast<int>(i);
  if (vertex_element < 0) fail(path, "has no vertex element");
  const Element& ve = elements[vertex_element];
  if (ve.count == 0) fail(path, "has 0 points");
  if (ve.count > options.max_points)
    fail(path, "has " + std::to_string(ve.count) + " points; the limit is " +
                   std::to_string(options.max_points));
  int ix = -1, iy = -1, iz = -1, ilabel = -1;
  for (size_t i = 0; i < ve.properties.size(); ++i) {
    const Property& p = ve.properties[i];
    if (!p.count_type.empty()) continue;
    if (p.name == "x") ix = static_cast<int>(i);
    if (p.name == "y") iy = static_cast<int>(i);
    if (p.name == "z") iz = static_cast<int>(i);
    if (p.name == "label") ilabel = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) fail(path, "the vertex element needs properties x, y and z");

  // Binary files: the vertex data must fit before we allocate (no list in vertices).
  const std::streamoff data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::uintmax_t file_size = static_cast<std::uintmax_t>(in.tellg());
  const std::uintmax_t remaining = file_size - static_cast<std::uintmax_t>(data_start);
  if (format != Format::kAscii) {
    bool fixed = true;
    std::uintmax_t vbytes = 0;
    for (const Property& p : ve.properties) {
      if (!p.count_type.empty()) fixed = false;
      vbytes += typeSize(p.type);
    }
    if (fixed && vertex_element == 0 && remaining < vbytes * ve.count)
      fail(path, "the header promises " + std::to_string(ve.count) + " vertices (" +
                     std::to_string(vbytes * ve.count) + " bytes) but only " +
                     std::to_string(remaining) + " bytes follow the header");
  } else if (remaining < 6 * ve.count) {  // "x y z\n" needs at least 6 characters
    fail(path, "the header promises " + std::to_string(ve.count) + " vertices but only " +
                   std::to_string(remaining) + " bytes of text follow the header");
  }
  std::vector<char> data(static_cast<std::size_t>(remaining));
  in.seekg(data_start);
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  Cursor cur(path, data, 0, format, line_no + 1);

  Scan scan;
  for (size_t e = 0; e <= static_cast<size_t>(vertex_element); ++e) {
    const Element& el = elements[e];
    const bool is_vertex = static_cast<int>(e) == vertex_element;
    if (is_vertex) {
      scan.points.resize(el.count);
      if (ilabel >= 0) scan.labels.resize(el.count);
    }
    for (std::uint64_t k = 0; k < el.count; ++k) {
      double xyz[3] = {0, 0, 0};
      for (size_t pi = 0; pi < el.properties.size(); ++pi) {
        const Property& p = el.properties[pi];
        if (!p.count_type.empty()) {
          const double len = cur.next(p.count_type);
          if (!(len >= 0) || len > 1e6) fail(path, "list length out of range", cur.line());
          for (int j = 0; j < static_cast<int>(len); ++j) cur.next(p.type);
          continue;
        }
        const double v = cur.next(p.type);
        if (!is_vertex) continue;
        const int ip = static_cast<int>(pi);
        if (ip == ix) xyz[0] = v;
        if (ip == iy) xyz[1] = v;
        if (ip == iz) xyz[2] = v;
        if (ip == ilabel) scan.labels[k] = static_cast<std::int32_t>(v);
      }
      cur.endLine();
      if (is_vertex)
        scan.points[k] = Eigen::Vector3f(static_cast<float>(xyz[0]), static_cast<float>(xyz[1]),
                                         static_cast<float>(xyz[2]));
    }
  }
  const bool grid = grid_cols > 0 && grid_rows > 1 &&
                    static_cast<std::uint64_t>(grid_cols * grid_rows) == ve.count;
  if ((grid_cols > 0 || grid_rows > 0) && !grid)
    fail(path, "obj_info num_cols " + std::to_string(grid_cols) + " × num_rows " +
                   std::to_string(grid_rows) + " does not match " + std::to_string(ve.count) +
                   " vertices");
  scan.width = grid ? static_cast<int>(grid_cols) : static_cast<int>(ve.count);
  scan.height = grid ? static_cast<int>(grid_rows) : 1;
  return scan;
}

}  // namespace fclass
