// The result of segmenting one scan: object-frame points, the support plane, primitive
// parts, their relations and the mid-level groups (blobs, containers).
//
// This is what recognizers consume. It knows no function and no class.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/depth_noise.h"
#include "engine/parts/primitive_part.h"

namespace fclass {

/// The support plane (ground or a board) found in the scan.
struct GroundInfo {
  bool found = false;  ///< false: no plane found; the object frame then comes from `up`
  /// Unit plane normal in the sensor frame, pointing to the sensor's side (= object +z).
  Eigen::Vector3d normal_sensor = Eigen::Vector3d::UnitZ();
  double offset_sensor = 0;  ///< m; plane: normal_sensor · p + offset_sensor = 0 (sensor frame)
  double rms = 0;            ///< m, rms distance of the plane's inliers to the plane
  int inliers = 0;           ///< number of scan points on the plane
  /// Indices into Scan::points of the plane's inliers (for rendering; may be subsampled).
  std::vector<int> scan_indices;
  /// What was removed with the plane (see SupportPlane::removed_base): points lower
  /// than removed_base + removed_factor · range² above it (m; range in m from the
  /// sensor). 0 when nothing was removed.
  double removed_base = 0, removed_factor = 0;
};

/// Wall-clock time of the segmentation stages, milliseconds (informational only:
/// never compared across runs).
struct SegmentTiming {
  double ground = 0, lowlevel = 0, parts = 0, midlevel = 0, total = 0;
};

/// A segmented scan in the object frame (see primitive_part.h): origin on the support
/// plane, +z up, metres.
struct SegmentedScan {
  std::string source;  ///< the scan file (for messages), may be empty

  /// Object-frame points kept after removing the ground and far background: the object
  /// and any clutter clusters. #points.
  std::vector<Eigen::Vector3d> points;
  /// Per point: its index in Scan::points (so organized-grid pixels can be recovered).
  std::vector<int> scan_index;
  /// Per point: its cluster (0 = the object, i.e. the cluster closest to the image
  /// centre / largest; 1.. = clutter), -1 when dropped as noise.
  std::vector<int> point_cluster;
  /// Per point: the part it belongs to (index into `parts`), -1 for none.
  std::vector<int> point_part;
  /// Per point: the low-level region it belongs to, -1 for none.
  std::vector<int> point_region;

  int grid_width = 0;   ///< Scan::width (for pixel = scan_index % width)
  int grid_height = 0;  ///< Scan::height (1 if unorganized)
  int stride = 1;       ///< Scan::stride: sensor pixels per grid step (strideScan)

  /// Rigid transform taking sensor-frame points (metres) to the object frame.
  Eigen::Isometry3d sensor_to_object = Eigen::Isometry3d::Identity();
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();  ///< m, object frame
  GroundInfo ground;
  int cluster_count = 0;  ///< number of clusters (object + clutter)
  /// Cluster refinement (engine/lowlevel/cluster_refinement.h): clusters cut off at a
  /// concave seam with a touching neighbour, and cluster pairs joined across an occluder.
  int clusters_parted = 0, clusters_joined = 0;

  std::vector<PrimitivePart> parts;  ///< parts[i].id == i
  std::vector<int> part_cluster;     ///< per part: its cluster id
  /// One entry per pair of parts that are adjacent in the region graph or closer than
  /// SegmentOptions' relation distance, sorted by (a, b), a < b.
  std::vector<PartRelation> relations;
  std::vector<Blob> blobs;
  std::vector<Container> containers;
  SegmentTiming timing;
  /// The sensor's depth noise (SegmentOptions::fit.depth_noise), for the recognizers'
  /// tolerances.
  DepthNoise depth_noise;

  /// The relation of parts a and b (any order), nullptr when none was recorded.
  const PartRelation* relation(int a, int b) const {
    if (a > b) std::swap(a, b);
    for (const PartRelation& r : relations)
      if (r.a == a && r.b == b) return &r;
    return nullptr;
  }
  /// m: the height above the support plane below which the scan cannot show anything
  /// at the object-frame point `p` (m), because points there were removed with the plane.
  double removedHeightAt(const Eigen::Vector3d& p) const {
    const double r2 = (p - sensor_origin).squaredNorm();
    return ground.removed_base + ground.removed_factor * r2;
  }
  /// m: the depth noise (one standard deviation along the ray) at the object-frame point
  /// `p` (m), from its range to the sensor.
  double noiseAt(const Eigen::Vector3d& p) const {
    return depth_noise.sigma((p - sensor_origin).norm());
  }
  /// Object-frame points of one part.
  std::vector<Eigen::Vector3d> partPoints(int part) const {
    std::vector<Eigen::Vector3d> out;
    for (int i : parts.at(part).point_indices) out.push_back(points[i]);
    return out;
  }
};

}  // namespace fclass
