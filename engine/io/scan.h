// A range scan as read from a file or made by the virtual scanner.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace fclass {

/// Points of one range image in the sensor frame: x right, y down, z forward, metres.
///
/// Organized scans keep their W×H grid (row-major, `points[v * width + u]`) and mark
/// holes (no return, NaN or zero depth in the file) with NaN coordinates. Unorganized
/// scans have `height == 1` and `width == points.size()` and contain no holes.
struct Scan {
  std::vector<Eigen::Vector3f> points;  ///< metres, sensor frame; NaN = hole
  int width = 0;                        ///< grid columns (points.size() if unorganized)
  int height = 0;                       ///< grid rows (1 if unorganized)
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();  ///< metres, sensor frame
  /// Optional per-point truth label (mesh part id from the virtual scanner); empty when
  /// the file has none, otherwise one entry per point, -1 for "no part" or holes.
  std::vector<std::int32_t> labels;
  std::string source;  ///< file the scan came from (for messages), may be empty
  /// Sensor pixels per point along each grid axis: 1 for a scan as the sensor took it,
  /// N for every N-th row and column of it (strideScan).
  int stride = 1;

  bool organized() const {
    return height > 1 && static_cast<size_t>(width) * height == points.size();
  }
  static bool isHole(const Eigen::Vector3f& p) { return !std::isfinite(p.z()); }
  /// Number of points that are not holes.
  size_t validCount() const {
    size_t n = 0;
    for (const auto& p : points) n += isHole(p) ? 0 : 1;
    return n;
  }
};

}  // namespace fclass
