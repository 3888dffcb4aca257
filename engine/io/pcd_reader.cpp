#include "engine/io/pcd_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/lzf.h"

namespace fclass {
namespace {

/// The largest ratio of unpacked to packed bytes an LZF stream can reach (a 264-byte
/// reference in 3 bytes is 88; rounded up).
constexpr std::uintmax_t kMaxLzfRatio = 100;

[[noreturn]] void fail(const std::string& path, const std::string& message, int line = 0) {
  throw InputError(SourceLocation{path, line, line > 0 ? 1 : 0}, message);
}

struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<int> sizes;
  std::vector<char> types;
  std::vector<int> counts;
  long long width = -1, height = -1, points = -1;
  std::string data;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< VIEWPOINT's translation (file units)
  std::size_t data_offset = 0;  ///< bytes from the file start to the first data byte
  int data_line = 0;            ///< 1-based line of the DATA entry
  std::size_t pointBytes() const {
    std::size_t n = 0;
    for (size_t i = 0; i < sizes.size(); ++i) n += static_cast<std::size_t>(sizes[i]) * counts[i];
    return n;
  }
  int fieldIndex(const std::string& name) const {
    for (size_t i = 0; i < fields.size(); ++i)
      if (fields[i] == name) return static_cast<int>(i);
    return -1;
  }
};

long long parseCount(const std::string& path, const std::string& key, const std::string& token,
                     int line) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != token.size() || v < 0)
    fail(path, key + " '" + token + "' is not a non-negative integer", line);
  return v;
}

/// Parses and validates the text header (everything up to and including DATA).
PcdHeader readHeader(const std::string& path, std::ifstream& in) {
  PcdHeader h;
  std::string line;
  int line_no = 0;
  bool have_count = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no > 64) fail(path, "no DATA line in the first 64 lines: not a PCD header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    std::vector<std::string> tok;
    for (std::string t; ss >> t;) tok.push_back(t);
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      h.fields = tok;
    } else if (key == "SIZE") {
      for (const auto& t : tok)
        h.sizes.push_back(static_cast<int>(parseCount(path, key, t, line_no)));
    } else if (key == "TYPE") {
      for (const auto& t : tok) {
        if (t.size() != 1 || (t[0] != 'F' && t[0] != 'I' && t[0] != 'U'))
          fail(path, "TYPE '" + t + "' is not one of F, I, U", line_no);
        h.types.push_back(t[0]);
      }
    } else if (key == "COUNT") {
      have_count = true;
      for (const auto& t : tok)
        h.counts.push_back(static_cast<int>(parseCount(path, key, t, line_no)));
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (tok.size() != 1) fail(path, key + " needs one value", line_no);
      long long v = parseCount(path, key, tok[0], line_no);
      (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = v;
    } else if (key == "VIEWPOINT") {
      if (tok.size() != 7) fail(path, "VIEWPOINT needs 7 values", line_no);
      for (int k = 0; k < 7; ++k) {
        char* end = nullptr;
        const float v = std::strtof(tok[k].c_str(), &end);
        if (end != tok[k].c_str() + tok[k].size() || !std::isfinite(v))
          fail(path, "VIEWPOINT value '" + tok[k] + "' is not a number", line_no);
        if (k < 3) h.viewpoint[k] = v;
      }
    } else if (key == "DATA") {
      if (tok.size() != 1) fail(path, "DATA needs one value", line_no);
      h.data = tok[0];
      h.data_line = line_no;
      h.data_offset = static_cast<std::size_t>(in.tellg());
      break;
    } else {
      fail(path, "unknown PCD header entry '" + key + "'", line_no);
    }
  }
  if (h.data.empty()) fail(path, "no DATA line: not a PCD file or a truncated header");
  if (h.fields.empty()) fail(path, "the header has no FIELDS");
  if (!have_count) h.counts.assign(h.fields.size(), 1);
  auto same = [&](const char* what, size_t n) {
    if (n != h.fields.size())
      fail(path, std::string(what) + " lists " + std::to_string(n) + " entries for " +
                     std::to_string(h.fields.size()) + " FIELDS");
  };
  same("SIZE", h.sizes.size());
  same("TYPE", h.types.size());
  same("COUNT", h.counts.size());
  for (size_t i = 0; i < h.fields.size(); ++i) {
    const int s = h.sizes[i];
    const bool ok = h.types[i] == 'F' ? (s == 4 || s == 8) : (s == 1 || s == 2 || s == 4 || s == 8);
    if (!ok)
      fail(path, "field '" + h.fields[i] + "' has SIZE " + std::to_string(s) +
                     ", impossible for TYPE " + h.types[i]);
    if (h.counts[i] < 1) fail(path, "field '" + h.fields[i] + "' has COUNT 0");
  }
  for (const char* axis : {"x", "y", "z"}) {
    const int i = h.fieldIndex(axis);
    if (i < 0) fail(path, std::string("has no field '") + axis + "'");
    if (h.types[i] != 'F' || h.counts[i] != 1)
      fail(path, std::string("field '") + axis + "' must be one float (TYPE F, COUNT 1)");
  }
  if (h.width < 0 || h.height < 0) fail(path, "the header needs WIDTH and HEIGHT");
  if (h.points < 0) h.points = h.width * h.height;
  if (h.width * h.height != h.points)
    fail(path, "WIDTH " + std::to_string(h.width) + " × HEIGHT " + std::to_string(h.height) +
                   " does not match POINTS " + std::to_string(h.points));
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
    fail(path, "DATA '" + h.data + "' is not ascii, binary or binary_compressed", h.data_line);
  return h;
}

/// Checks that the bytes after a binary header can hold what the header promises (ascii
/// bodies are checked line by line as they are read).
void checkData(const std::string& path, const PcdHeader& h, std::ifstream& in,
               std::uintmax_t file_size) {
  const std::uintmax_t remaining = file_size - h.data_offset;
  const std::uintmax_t needed = static_cast<std::uintmax_t>(h.points) * h.pointBytes();
  const std::string promise = "the header promises " + std::to_string(h.points) + " points";
  if (h.data == "binary") {
    if (remaining < needed)
      fail(path, promise + " (" + std::to_string(needed) + " bytes) but only " +
                     std::to_string(remaining) + " bytes follow the header");
  } else if (h.data == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};
    if (remaining < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
      fail(path, promise + " but the compressed block is missing");
    if (sizes[1] != needed)
      fail(path, promise + " (" + std::to_string(needed) +
                     " bytes) but the compressed block unpacks to " + std::to_string(sizes[1]) +
                     " bytes");
    if (sizes[0] > remaining - 8)
      fail(path, "the compressed block claims " + std::to_string(sizes[0]) + " bytes but only " +
                     std::to_string(remaining - 8) + " follow (truncated file)");
    // LZF packs at most 264 bytes into a 3-byte reference: a block claiming more than
    // kMaxLzfRatio times its size is a lie, refused before the buffer is allocated.
    if (static_cast<std::uintmax_t>(sizes[0]) * kMaxLzfRatio < sizes[1])
      fail(path, "the compressed block of " + std::to_string(sizes[0]) +
                     " bytes cannot unpack to " + std::to_string(sizes[1]) + " bytes");
  }
}

/// Reads a value of PCD TYPE `type` (F, I, U) and SIZE `size` (bytes) at `p` as double.
double readValue(const std::uint8_t* p, char type, int size) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  if (type == 'F') return size == 4 ? get(float{}) : get(double{});
  if (type == 'I') {
    switch (size) {
      case 1:
        return get(std::int8_t{});
      case 2:
        return get(std::int16_t{});
      case 4:
        return get(std::int32_t{});
      default:
        return get(std::int64_t{});
    }
  }
  switch (size) {
    case 1:
      return get(std::uint8_t{});
    case 2:
      return get(std::uint16_t{});
    case 4:
      return get(std::uint32_t{});
    default:
      return get(std::uint64_t{});
  }
}

/// A part label read as the number `v` from a field of PCD TYPE I or U and SIZE `size`.
/// 4-byte unsigned labels are taken as their 32-bit two's complement (0xFFFFFFFF is -1,
/// "no part", as tools with unsigned labels write it); other values outside the 32-bit
/// range are an error.
std::int32_t labelValue(const std::string& path, double v, char type, int size, int line = 0) {
  if (type == 'U' && size == 4 && v > INT32_MAX && v <= UINT32_MAX) v -= 4294967296.0;
  if (!(v >= INT32_MIN && v <= INT32_MAX))
    fail(path, "label " + std::to_string(v) + " is outside the 32-bit range", line);
  return static_cast<std::int32_t>(v);
}

/// The index of the integer `label` field, or -1 (none, or a float one: not part labels).
int labelField(const PcdHeader& h) {
  const int f = h.fieldIndex("label");
  return f >= 0 && h.types[f] != 'F' ? f : -1;
}

/// A scan with the header's grid and viewpoint, without points yet.
Scan emptyScan(const PcdHeader& h) {
  Scan scan;
  scan.width = static_cast<int>(h.width);
  scan.height = static_cast<int>(h.height);
  scan.sensor_origin = h.viewpoint;
  return scan;
}

/// The points of a binary or binary_compressed body. binary: points one after the other, fields in
/// header order. binary_compressed: one LZF block (compressed and unpacked sizes first, checked by
/// checkData) that unpacks to each field's values for all points, field after field.
Scan decodeBinary(const std::string& path, const PcdHeader& h) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  const std::size_t n = static_cast<std::size_t>(h.points), point_bytes = h.pointBytes();
  std::vector<std::uint8_t> body(n * point_bytes);
  if (h.data == "binary") {
    if (!in.read(reinterpret_cast<char*>(body.data()), static_cast<std::streamsize>(body.size())))
      fail(path, "could not read the point data");
  } else {
    std::uint32_t sizes[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes), 8);
    std::vector<char> packed(sizes[0]);
    if (!in || !in.read(packed.data(), static_cast<std::streamsize>(packed.size())))
      fail(path, "could not read the compressed block");
    if (lzfDecompress(reinterpret_cast<const std::uint8_t*>(packed.data()), sizes[0], body.data(),
                      sizes[1]) != sizes[1])
      fail(path, "the compressed block is corrupt (LZF data does not unpack to " +
                     std::to_string(sizes[1]) + " bytes)");
  }
  // Field f of point i is at base[f] + i * stride[f].
  const bool by_field = h.data == "binary_compressed";
  std::vector<std::size_t> base(h.fields.size()), stride(h.fields.size());
  std::size_t offset = 0;
  for (size_t f = 0; f < h.fields.size(); ++f) {
    const std::size_t bytes = static_cast<std::size_t>(h.sizes[f]) * h.counts[f];
    base[f] = by_field ? offset * n : offset;
    stride[f] = by_field ? bytes : point_bytes;
    offset += bytes;
  }
  const int fx = h.fieldIndex("x"), fy = h.fieldIndex("y"), fz = h.fieldIndex("z");
  const int fl = labelField(h);
  const bool labels = fl >= 0;
  Scan scan = emptyScan(h);
  scan.points.resize(n);
  if (labels) scan.labels.resize(n);
  auto at = [&](int f, std::size_t i) { return body.data() + base[f] + i * stride[f]; };
  for (std::size_t i = 0; i < n; ++i) {
    scan.points[i] = Eigen::Vector3f(static_cast<float>(readValue(at(fx, i), 'F', h.sizes[fx])),
                                     static_cast<float>(readValue(at(fy, i), 'F', h.sizes[fy])),
                                     static_cast<float>(readValue(at(fz, i), 'F', h.sizes[fz])));
    if (labels)
      scan.labels[i] = labelValue(path, readValue(at(fl, i), h.types[fl], h.sizes[fl]), h.types[fl],
                                  h.sizes[fl]);
  }
  return scan;
}

/// The points of an ascii body: one non-empty line per point with every value of every
/// field (COUNT values each), in header order.
Scan decodeAscii(const std::string& path, const PcdHeader& h) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  std::size_t values = 0;
  std::vector<std::size_t> first(h.fields.size());  // index of a field's first value
  for (size_t f = 0; f < h.fields.size(); ++f) {
    first[f] = values;
    values += static_cast<std::size_t>(h.counts[f]);
  }
  const int fx = h.fieldIndex("x"), fy = h.fieldIndex("y"), fz = h.fieldIndex("z");
  const int fl = labelField(h);
  const bool labels = fl >= 0;
  Scan scan = emptyScan(h);
  // Not all of POINTS up front: a short file may promise millions.
  scan.points.reserve(static_cast<std::size_t>(std::min<long long>(h.points, 1 << 20)));
  const std::string promise = "the header promises " + std::to_string(h.points) + " points";
  std::string line;
  std::vector<std::string> tok;
  int line_no = h.data_line;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (static_cast<long long>(scan.points.size()) == h.points)
      fail(path, promise + " but the file holds more data lines");
    std::istringstream ss(line);
    tok.clear();
    for (std::string t; ss >> t;) tok.push_back(t);
    if (tok.size() != values)
      fail(path,
           "data line has " + std::to_string(tok.size()) + " values; FIELDS/COUNT need " +
               std::to_string(values),
           line_no);
    // A field's first value, as the header types it ("nan" and "inf" are numbers).
    auto value = [&](int f) -> double {
      const std::string& t = tok[first[f]];
      char* end = nullptr;
      double v = 0;
      if (h.types[f] != 'F')
        v = h.types[f] == 'I' ? static_cast<double>(std::strtoll(t.c_str(), &end, 10))
                              : static_cast<double>(std::strtoull(t.c_str(), &end, 10));
      else
        v = h.sizes[f] == 4 ? std::strtof(t.c_str(), &end) : std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size())
        fail(path, "field '" + h.fields[f] + "' value '" + t + "' is not a number", line_no);
      return v;
    };
    scan.points.emplace_back(static_cast<float>(value(fx)), static_cast<float>(value(fy)),
                             static_cast<float>(value(fz)));
    if (labels)
      scan.labels.push_back(labelValue(path, value(fl), h.types[fl], h.sizes[fl], line_no));
  }
  if (static_cast<long long>(scan.points.size()) != h.points)
    fail(path,
         promise + " but the file holds " + std::to_string(scan.points.size()) + " data lines");
  return scan;
}

}  // namespace

Scan readPcd(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open for reading");
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<std::uintmax_t>(in.tellg());
  in.seekg(0);
  const PcdHeader h = readHeader(path, in);
  if (h.points == 0) fail(path, "has 0 points");
  if (static_cast<unsigned long long>(h.points) > options.max_points)
    fail(path, "has " + std::to_string(h.points) + " points; the limit is " +
                   std::to_string(options.max_points));
  checkData(path, h, in, file_size);
  in.close();
  return h.data == "ascii" ? decodeAscii(path, h) : decodeBinary(path, h);
}

}  // namespace fclass
