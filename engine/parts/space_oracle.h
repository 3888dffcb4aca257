// Free-space queries against a range scan, for recognizers' clearance tests.
//
// A point of space is *free* when the sensor saw through it (the measured surface on
// its line of sight lies clearly farther), *occupied* when the measured surface is at
// its depth, and *unknown* when it lies behind a measured surface, in a hole, or
// outside the sensor's field of view. Space the sensor could not see is never free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "engine/io/scan.h"

namespace fclass {

enum class SpaceState { kFree, kOccupied, kUnknown };

/// "free", "occupied" or "unknown".
const char* spaceStateName(SpaceState s);

/// Pinhole intrinsics of an organized grid: u = fx·x/z + cx, v = fy·y/z + cy (pixels,
/// sensor frame, z forward).
struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double rms_px = 0;  ///< rms reprojection residual of the least-squares fit, pixels
};

/// Counts of volume samples in each state.
struct SpaceCensus {
  int free = 0, occupied = 0, unknown = 0;
  int total() const { return free + occupied + unknown; }
  /// Counts one sample in state `s`.
  void add(SpaceState s) {
    switch (s) {
      case SpaceState::kFree:
        ++free;
        break;
      case SpaceState::kOccupied:
        ++occupied;
        break;
      case SpaceState::kUnknown:
        ++unknown;
        break;
    }
  }
  double freeFraction() const { return total() ? double(free) / total() : 0.0; }
  double occupiedFraction() const { return total() ? double(occupied) / total() : 0.0; }
  double unknownFraction() const { return total() ? double(unknown) / total() : 0.0; }
};

struct SpaceOracleOptions {
  /// A measured depth within ±(tolerance_abs + tolerance_rel·depth) of the query's depth
  /// counts as occupied. Metres / fraction of depth (Kinect noise grows with depth).
  double tolerance_abs = 0.005;
  double tolerance_rel = 0.01;
  /// Organized grids whose pinhole fit has an rms residual above this (pixels) are not
  /// pinhole cameras (e.g. Cyberware scanners); they use the angular grid instead.
  double max_pinhole_rms_px = 0.5;
  /// Pixel window radius searched for an occupying surface around the projected pixel
  /// (1 → 3×3): noise and the pixel footprint make exact hits rare.
  int window = 1;
};

/// How the oracle indexes the scan's rays.
enum class SpaceOracleMode {
  kPinhole,  ///< organized grid with fitted pinhole intrinsics; depth = z
  kAngular,  ///< binned azimuth/elevation grid about the sensor; depth = range
  kEmpty,    ///< no valid points: everything is unknown
};

/// Answers free-space queries against one scan. Immutable after construction, cheap
/// to query (O(window²) per point).
class SpaceOracle {
 public:
  /// `scan`: the range image (sensor frame, metres). `sensor_to_object`: the rigid
  /// transform to the frame in which queries are given (e.g.
  /// SegmentedScan::sensor_to_object).
  SpaceOracle(const Scan& scan, const Eigen::Isometry3d& sensor_to_object,
              SpaceOracleOptions options = {});

  /// State of one point, given in the query (object) frame, metres.
  SpaceState query(const Eigen::Vector3d& p) const;

  /// Census of a grid of samples with spacing `step` (m) filling the oriented box with
  /// centre `center`, unit axes in the columns of `axes` and full side lengths
  /// `extents` (m), all in the query frame. At least one sample per axis.
  SpaceCensus censusBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                        const Eigen::Vector3d& extents, double step) const;

  /// Census of samples with spacing `step` (m) filling the solid cylinder whose base
  /// disc is centred at `base` with unit `axis`, `radius` and `height` (m).
  SpaceCensus censusCylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis,
                             double radius, double height, double step) const;

  SpaceOracleMode mode() const { return mode_; }
  /// Meaningful in kPinhole mode (also filled with the rejected fit otherwise).
  const PinholeIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  SpaceState classify(double measured, double depth) const;
  SpaceState queryPinhole(const Eigen::Vector3d& ps) const;
  SpaceState queryAngular(const Eigen::Vector3d& ps) const;

  SpaceOracleOptions options_;
  SpaceOracleMode mode_ = SpaceOracleMode::kEmpty;
  Eigen::Isometry3d object_to_sensor_ = Eigen::Isometry3d::Identity();
  PinholeIntrinsics intrinsics_;
  int width_ = 0, height_ = 0;
  std::vector<float> depth_;  ///< per grid cell: measured depth (m), NaN = no return
  // Angular grid: a frame whose z is the mean viewing direction from `origin_`.
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d view_ = Eigen::Matrix3d::Identity();  ///< rows: angular-frame axes
  double az0_ = 0, el0_ = 0, bin_ = 1;                  ///< rad
};

}  // namespace fclass
