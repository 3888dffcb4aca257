#include "engine/io/pcd_reader.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "engine/core/error.h"

namespace fclass {
namespace {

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

/// Checks that the bytes after the header can hold what the header promises.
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
  } else {  // ascii: one non-empty line per point, each with every value
    std::size_t values = 0;
    for (int c : h.counts) values += static_cast<std::size_t>(c);
    std::string line;
    long long lines = 0;
    int line_no = h.data_line;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      ++lines;
      if (lines > h.points) break;
      std::istringstream ss(line);
      std::size_t n = 0;
      for (std::string t; ss >> t;) ++n;
      if (n != values)
        fail(path,
             "data line has " + std::to_string(n) + " values; FIELDS/COUNT need " +
                 std::to_string(values),
             line_no);
    }
    if (lines != h.points)
      fail(path, promise + " but the file holds " +
                     (lines > h.points ? std::string("more") : std::to_string(lines)) +
                     " data lines");
  }
}

/// Reads a value of the given PCL datatype at `p` as double.
double readValue(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case pcl::PCLPointField::UINT8: {
      std::uint8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case pcl::PCLPointField::INT16: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case pcl::PCLPointField::UINT16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case pcl::PCLPointField::INT32: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::UINT32: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT64: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

/// Silences PCL's console for the lifetime of the object (our errors are one line).
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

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

  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  {
    QuietPcl quiet;
    pcl::PCDReader reader;
    if (reader.read(path, cloud, origin, orientation, version) < 0)
      fail(path, "PCL could not read the point data (corrupt file)");
  }
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (n != static_cast<std::size_t>(h.points) || cloud.data.size() < n * cloud.point_step)
    fail(path, "PCL read " + std::to_string(n) + " points where the header promises " +
                   std::to_string(h.points));

  const pcl::PCLPointField* fx = nullptr;
  const pcl::PCLPointField* fy = nullptr;
  const pcl::PCLPointField* fz = nullptr;
  const pcl::PCLPointField* flabel = nullptr;
  for (const auto& f : cloud.fields) {
    if (f.name == "x") fx = &f;
    if (f.name == "y") fy = &f;
    if (f.name == "z") fz = &f;
    if (f.name == "label" && f.datatype != pcl::PCLPointField::FLOAT32 &&
        f.datatype != pcl::PCLPointField::FLOAT64)
      flabel = &f;
  }
  if (!fx || !fy || !fz) fail(path, "PCL found no x, y, z fields");

  Scan scan;
  scan.width = static_cast<int>(cloud.width);
  scan.height = static_cast<int>(cloud.height);
  scan.points.resize(n);
  if (flabel) scan.labels.resize(n);
  scan.sensor_origin = origin.head<3>();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = cloud.data.data() + i * cloud.point_step;
    scan.points[i] = Eigen::Vector3f(static_cast<float>(readValue(p + fx->offset, fx->datatype)),
                                     static_cast<float>(readValue(p + fy->offset, fy->datatype)),
                                     static_cast<float>(readValue(p + fz->offset, fz->datatype)));
    if (flabel)
      scan.labels[i] = static_cast<std::int32_t>(readValue(p + flabel->offset, flabel->datatype));
  }
  return scan;
}

}  // namespace fclass
