#include "engine/io/pcd_writer.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/lzf.h"

namespace fclass {

namespace {

/// The shortest of %.6g and %.9g that reads back as the same float ("0.5", not
/// "0.500000007").
std::string shortest(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(v));
  if (std::strtof(buf, nullptr) != v)
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

/// Appends the 4 bytes of `v` (float or int32, little-endian as in memory).
template <class T>
void appendBytes(std::vector<std::uint8_t>& out, T v) {
  static_assert(sizeof(T) == 4, "PCD fields written here are 4 bytes");
  std::uint8_t b[4];
  std::memcpy(b, &v, 4);
  out.insert(out.end(), b, b + 4);
}

}  // namespace

void writePcd(const Scan& scan, const std::string& path, bool with_labels) {
  const size_t n = scan.points.size();
  if (scan.width < 0 || scan.height < 0 ||
      static_cast<size_t>(scan.width) * static_cast<size_t>(scan.height) != n || n == 0) {
    throw std::invalid_argument("writePcd: scan of " + std::to_string(n) + " points is not " +
                                std::to_string(scan.width) + "x" + std::to_string(scan.height));
  }
  const bool labels = with_labels && !scan.labels.empty();
  if (labels && scan.labels.size() != n) {
    throw std::invalid_argument("writePcd: " + std::to_string(scan.labels.size()) + " labels for " +
                                std::to_string(n) + " points");
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw InputError(path + ": cannot write PCD file: directory " + parent.string() +
                     " does not exist");
  }
  // binary_compressed: all x, then all y, all z (and all labels), LZF-packed.
  std::vector<std::uint8_t> body;
  body.reserve(n * (labels ? 16 : 12));
  for (int axis = 0; axis < 3; ++axis)
    for (const Eigen::Vector3f& p : scan.points) appendBytes(body, p[axis]);
  if (labels)
    for (std::int32_t l : scan.labels) appendBytes(body, l);
  const std::vector<std::uint8_t> packed = lzfCompress(body.data(), body.size());

  std::string header = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  header += labels ? "FIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F I\nCOUNT 1 1 1 1\n"
                   : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  header += "WIDTH " + std::to_string(scan.width) + "\nHEIGHT " + std::to_string(scan.height) +
            "\nVIEWPOINT " + shortest(scan.sensor_origin.x()) + " " +
            shortest(scan.sensor_origin.y()) + " " + shortest(scan.sensor_origin.z()) +
            " 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA binary_compressed\n";
  std::ofstream out(path, std::ios::binary);
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(packed.size()),
                                  static_cast<std::uint32_t>(body.size())};
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
  out.write(reinterpret_cast<const char*>(packed.data()),
            static_cast<std::streamsize>(packed.size()));
  out.close();
  if (!out) throw InputError(path + ": cannot write PCD file");
}

}  // namespace fclass
