// The output of the low level (paper section 4.1, first part): support plane, object
// frame, isolated object and clutter clusters, per-point normals and edges, the
// over-segmentation into regions and the region connectivity graph.
//
// This is the contract between engine/lowlevel and engine/parts. Everything is in the
// *sensor frame* (x right, y down, z forward, metres) unless a field says otherwise;
// `ObjectFrame` converts to the object frame the parts use (origin on the support
// plane below the object's centroid, +z up). Point indices are always indices into
// the `Scan::points` the result was computed from (grid index `v * width + u` on
// organized scans), so the scan must outlive any use of the indices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace fclass {

/// Where the up vector came from.
enum class UpSource {
  kSupportPlane,  ///< a support plane was detected in the scan; up = its normal
  kGiven,         ///< `--up X,Y,Z` was given and no plane along it was found
  kGivenPlane,    ///< `--up` was given and a support plane along it was found
  kAssumed,       ///< no `--up`, no plane found: up = LowLevelOptions::expected_up
};

/// The plane the object stands on, `normal · p + offset = 0` for points p on it.
struct SupportPlane {
  /// True when a plane was found in the data (kSupportPlane, kGivenPlane). When false
  /// (kGiven, kAssumed) the plane is synthetic: normal = the given (or expected) up,
  /// through the lowest valid points along it (a low percentile of their heights), and
  /// nothing is removed as ground.
  bool found = false;
  UpSource source = UpSource::kSupportPlane;
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitY();  ///< unit, sensor frame, points up
  double offset = 0;         ///< m; height of the sensor origin above the plane
  int inlier_count = 0;      ///< scan points within the inlier band of the plane
  double rms = 0;            ///< m, rms distance of the inliers to the plane
  std::vector<int> inliers;  ///< indices of the plane's points (empty when !found)
  /// What object isolation removed with the plane: every point lower than
  /// removed_base + removed_factor · range² above it (m; range = the point's distance
  /// from the sensor, m). Parts reaching the ground are seen to end that high. Both 0
  /// when nothing was removed (!found).
  double removed_base = 0, removed_factor = 0;

  /// Signed height of `p` (m, sensor frame) above the plane, positive on the up side.
  double height(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
  /// m, the height below which points at `range` (m) were removed with the plane.
  double removedHeight(double range) const { return removed_base + removed_factor * range * range; }
};

/// Rigid transform between the sensor frame and the object frame.
///
/// Object frame: origin = the orthogonal projection of the object's centroid onto the
/// support plane; +z = up (the support plane's normal); +x = the sensor's +x axis
/// projected onto the plane (the sensor's z axis when x is nearly vertical); +y = z × x.
/// Metres in both frames.
struct ObjectFrame {
  Eigen::Isometry3d sensor_to_object = Eigen::Isometry3d::Identity();

  Eigen::Vector3d toObject(const Eigen::Vector3d& p_sensor) const {
    return sensor_to_object * p_sensor;
  }
  Eigen::Vector3d toObject(const Eigen::Vector3f& p_sensor) const {
    return sensor_to_object * p_sensor.cast<double>();
  }
  /// Rotates a direction (e.g. a normal) from the sensor frame to the object frame.
  Eigen::Vector3d directionToObject(const Eigen::Vector3d& d_sensor) const {
    return sensor_to_object.linear() * d_sensor;
  }
  Eigen::Isometry3d objectToSensor() const { return sensor_to_object.inverse(); }
};

/// A Euclidean cluster of above-plane points.
struct Cluster {
  std::vector<int> point_indices;                      ///< into Scan::points, ascending
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m, sensor frame
  double max_height = 0;                               ///< m, highest point above the support plane
};

/// Bits of `LowLevelResult::edge_flags`.
enum EdgeFlag : std::uint8_t {
  kJumpEdge = 1,    ///< depth discontinuity to a neighbour (see LowLevelOptions)
  kCreaseEdge = 2,  ///< normal discontinuity (high surface variation)
};

/// One region of the over-segmentation: a smooth, depth-continuous patch.
struct Region {
  int id = -1;                                         ///< index in LowLevelResult::regions
  int cluster = -1;                                    ///< index in LowLevelResult::clusters
  std::vector<int> point_indices;                      ///< into Scan::points, ascending
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m, sensor frame
  /// Unit mean of the normals of the region's edge-free points (of all its points when
  /// every one is an edge point), oriented toward the sensor, sensor frame.
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
  double mean_curvature = 0;   ///< mean surface variation λ0/(λ0+λ1+λ2), in [0, 1/3]
  double mean_range = 0;       ///< m, mean distance of the points from the sensor origin
  int jump_edge_points = 0;    ///< points of the region flagged kJumpEdge
  int crease_edge_points = 0;  ///< points of the region flagged kCreaseEdge
};

/// How two adjacent regions meet (paper section 4.1).
enum class RegionConnection {
  kConnected,     ///< depths continue across the shared boundary
  kOccluded,      ///< consistent depth jump: `occluder` passes in front of the other
  kDisconnected,  ///< adjacent in the image only across holes / inconsistent jumps
};

/// One edge of the region connectivity graph (only adjacent pairs are listed).
struct RegionAdjacency {
  int a = -1, b = -1;  ///< region ids, a < b
  RegionConnection connection = RegionConnection::kDisconnected;
  int occluder = -1;         ///< kOccluded: the nearer region's id (a or b); else -1
  int boundary_length = 0;   ///< neighbour links across the shared boundary (≈ pixels)
  int continuous_links = 0;  ///< links whose depth difference is below the jump threshold
  int jump_links = 0;        ///< links with a depth jump
  int a_nearer_links = 0;    ///< jump links where region a is the nearer side
  /// m, mean over jump links of range(b side) − range(a side); > 0: a is in front.
  double mean_jump = 0;
};

/// Milliseconds of thread CPU time per stage (the stages are single-threaded), for the
/// benchmark and reports. Not part of the deterministic output.
struct LowLevelTiming {
  double neighbourhood_ms = 0;  ///< k-NN graph (unorganized scans only)
  double support_plane_ms = 0;
  double isolation_ms = 0;
  double normals_ms = 0;
  double edges_ms = 0;
  double regions_ms = 0;
  double graph_ms = 0;
  double total_ms = 0;
};

/// What cluster refinement (cluster_refinement.h) changed after isolation.
struct ClusterRefinement {
  int seams = 0;    ///< region pairs meeting in a concave seam (cut or not)
  int splits = 0;   ///< clusters added by cutting at seams
  int bridges = 0;  ///< cluster pairs joined across an occluder
};

/// Everything the low level produces for one scan.
struct LowLevelResult {
  SupportPlane ground;
  ObjectFrame frame;
  /// Up vector, unit, sensor frame (= ground.normal).
  Eigen::Vector3d up = -Eigen::Vector3d::UnitY();

  /// The object: the largest cluster's points, ascending indices into Scan::points.
  std::vector<int> object_indices;
  /// All clusters above the plane with at least LowLevelOptions::min_cluster_points
  /// points, largest first; clusters[0] is the object. The others are clutter.
  std::vector<Cluster> clusters;

  /// Per scan point (size = Scan::points.size()):
  std::vector<Eigen::Vector3f> normals;  ///< unit, toward the sensor; NaN where not computed
  /// (computed on every cluster point, and on the plane finder's subsample)
  std::vector<float> curvature;          ///< surface variation; NaN where not computed
  std::vector<std::uint8_t> edge_flags;  ///< EdgeFlag bits; 0 off the clusters
  std::vector<int> cluster_of;           ///< cluster index or -1
  std::vector<int> region_of;            ///< region id or -1 (holes, plane, tiny regions)

  /// Over-segmentation of every cluster's points (object and clutter), ordered by the
  /// cluster they were grown in (before refinement) then by first point index.
  std::vector<Region> regions;
  /// The region connectivity graph, sorted by (a, b).
  std::vector<RegionAdjacency> graph;
  ClusterRefinement refinement;

  LowLevelTiming timing;
};

}  // namespace fclass
