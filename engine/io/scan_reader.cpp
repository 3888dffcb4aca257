#include "engine/io/scan_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/io/pcd_reader.h"
#include "engine/io/ply_reader.h"
#include "engine/io/scan_stride.h"
#include "engine/io/xyz_reader.h"

namespace fclass {

bool ReadOptions::IsValid(std::string* why) const {
  if (!lengthUnitScale(units)) {
    if (why) *why = "units: '" + units + "' is not a length unit for scans (m, cm, mm)";
    return false;
  }
  if (max_points == 0) {
    if (why) *why = "max_points: 0 must be at least 1";
    return false;
  }
  if (stride < 1 || stride > kMaxStride) {
    if (why)
      *why = "stride: " + std::to_string(stride) + " must be in [1, " + std::to_string(kMaxStride) +
             "]";
    return false;
  }
  return true;
}

const Registry<ScanReaderFn>& scanReaders() {
  static const Registry<ScanReaderFn> registry = [] {
    Registry<ScanReaderFn> r;
    r.add("pcd", &readPcd);
    r.add("ply", &readPly);
    r.add("xyz", &readXyz);
    return r;
  }();
  return registry;
}

namespace {

/// Largest plausible coordinate magnitude after scaling to metres: anything beyond is
/// a file whose field types or units are wrong.
constexpr double kMaxCoordinate = 1e5;

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

Scan readScan(const std::string& path, const ReadOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(SourceLocation{path, 0, 0}, why);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(SourceLocation{path, 0, 0},
                     std::filesystem::exists(path, ec) ? "is not a regular file" : "no such file");
  }
  const std::string ext = lowerExtension(path);
  const ScanReaderFn* reader = scanReaders().find(ext);
  if (!reader) {
    throw InputError(SourceLocation{path, 0, 0}, "unknown scan format '." + ext + "' (known: " +
                                                     joinIds(scanReaders().ids()) + ")");
  }
  Scan scan = (*reader)(path, options);
  scan.source = path;
  const double scale = *lengthUnitScale(options.units);

  if (scan.points.empty()) throw InputError(SourceLocation{path, 0, 0}, "has 0 points");
  if (scan.points.size() > options.max_points) {
    throw InputError(SourceLocation{path, 0, 0}, "has " + std::to_string(scan.points.size()) +
                                                     " points; the limit is " +
                                                     std::to_string(options.max_points));
  }
  const bool organized = scan.organized();
  if (!organized) {
    scan.width = static_cast<int>(scan.points.size());
    scan.height = 1;
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  size_t valid = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    Eigen::Vector3f& p = scan.points[i];
    // Holes: any non-finite coordinate, or zero depth (the "no return" marker of
    // depth cameras, which write 0 or (0, 0, 0)).
    if (!p.allFinite() || p.z() == 0.0f) {
      p = Eigen::Vector3f::Constant(nan);
      if (!scan.labels.empty()) scan.labels[i] = -1;
      continue;
    }
    p *= static_cast<float>(scale);
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      std::ostringstream msg;
      msg << "point " << i << " has the coordinate " << p.cwiseAbs().maxCoeff() << " m, beyond "
          << kMaxCoordinate << " m (wrong field types or units?)";
      throw InputError(SourceLocation{path, 0, 0}, msg.str());
    }
    ++valid;
  }
  scan.sensor_origin *= static_cast<float>(scale);
  if (valid == 0) {
    throw InputError(SourceLocation{path, 0, 0}, "no valid point: all " +
                                                     std::to_string(scan.points.size()) +
                                                     " points are NaN or at zero depth");
  }
  if (!organized && valid != scan.points.size()) {
    // Unorganized scans carry no holes (Scan's contract): drop them.
    size_t out = 0;
    for (size_t i = 0; i < scan.points.size(); ++i) {
      if (Scan::isHole(scan.points[i])) continue;
      scan.points[out] = scan.points[i];
      if (!scan.labels.empty()) scan.labels[out] = scan.labels[i];
      ++out;
    }
    scan.points.resize(out);
    if (!scan.labels.empty()) scan.labels.resize(out);
    scan.width = static_cast<int>(out);
  }
  if (options.stride == 1) return scan;
  Scan strided = strideScan(scan, options.stride);
  if (strided.validCount() == 0) {
    throw InputError(SourceLocation{path, 0, 0},
                     "no valid point is left at stride " + std::to_string(options.stride) + " (" +
                         std::to_string(valid) + " valid of " + std::to_string(scan.points.size()) +
                         " before)");
  }
  return strided;
}

}  // namespace fclass
