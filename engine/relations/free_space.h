// Clearance and free-space tests against the scan itself (paper 4.3.1: "the amount of
// space, relative to the placeable, that should be clear of obstacles").
//
// A volume is sampled on a regular grid. A sample is *occupied* when a point of the scan
// (any part, any cluster, or no part at all) lies in its cell; otherwise it is *free*
// when the space oracle says the sensor saw through it, and *unknown* when it could not
// be seen (behind a surface, in a hole, outside the view) or when there is no oracle.
// Unseen space is never counted as free.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>

#include "engine/parts/segmented_scan.h"
#include "engine/parts/space_oracle.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

struct VolumeCensus {
  int samples = 0, occupied = 0, free = 0, unknown = 0;
  int points_inside = 0;  ///< scan points inside the volume
  /// Those points by the part they belong to (-1: none), for messages.
  std::map<int, int> points_by_part;
  /// Columns of samples along the box's third axis (e.g. the surface normal): a column
  /// is blocked when any of its samples is occupied. The blocked fraction is the part of
  /// the volume's cross-section that something stands in, whatever its thickness.
  int columns = 0, blocked_columns = 0;
  double blockedFraction() const { return columns ? double(blocked_columns) / columns : 0.0; }
  double occupiedFraction() const { return samples ? double(occupied) / samples : 0.0; }
  double freeFraction() const { return samples ? double(free) / samples : 0.0; }
  double unknownFraction() const { return samples ? double(unknown) / samples : 1.0; }
};

/// Most samples one volume test uses; the step grows to stay below it.
inline constexpr int kMaxVolumeSamples = 20000;

/// Census of the oriented box (centre, unit axes in the columns of `axes`, full side
/// lengths `extents`, object frame, m) with sample spacing `step` (m; at least one
/// sample per axis).
VolumeCensus censusBox(const SegmentedScan& scan, const SpaceOracle* space,
                       const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                       const Eigen::Vector3d& extents, double step,
                       const std::function<bool(const Eigen::Vector3d&)>& keep = nullptr);

/// censusBox counting only the scan points `candidates` (indices into scan.points) as
/// the ones that may lie inside: for many small boxes in one region, gather that
/// region's points once.
VolumeCensus censusBoxAmong(const SegmentedScan& scan, const SpaceOracle* space,
                            const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                            const Eigen::Vector3d& extents, double step,
                            const std::vector<int>& candidates);

/// The grade of a volume that must be free: 0 when more than `max_blocked_fraction` of
/// its columns are blocked by scan points, else 1 − 0.5 × unknown fraction (space that
/// could not be seen halves the confidence at most; it never fails the test).
double clearanceGrade(const VolumeCensus& c, double max_blocked_fraction);

/// "scan points block 12 of 240 columns (5.0%), 40% unseen (points of part 3: 40, no
/// part: 2)" for messages (whose points only when some column is blocked).
std::string describeCensus(const VolumeCensus& c);

/// An oriented box (object frame, m): centre, unit axes in columns, full side lengths.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
};

/// The box standing on a surface: its base is the surface's rectangle (principal axes
/// 0 and 1 of `s`, both sides scaled by `shrink`), raised by `margin` (m) along the
/// surface's upward normal (`s.normal`), and `height` − `margin` tall (m).
Box boxAboveSurface(const PartSetShape& s, double height, double margin, double shrink);

/// `keep` (optional) restricts the volume to the cells of the box whose centre, in box
/// coordinates (m, origin at the box centre, along its axes), it accepts.
VolumeCensus censusBox(const SegmentedScan& scan, const SpaceOracle* space, const Box& box,
                       double step,
                       const std::function<bool(const Eigen::Vector3d&)>& keep = nullptr);

}  // namespace fclass
