// Geometry of primitive parts and sets of them, shared by relations and recognizers.
//
// Frame: the object frame of SegmentedScan (origin on the support plane, +z up,
// metres). "Ground projection" drops z.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "engine/parts/segmented_scan.h"

namespace fclass {

/// Convex hull of 2-D points, counter-clockwise, without collinear points (Andrew's
/// monotone chain). Fewer than 3 distinct non-collinear points give the extreme points
/// (a segment or a point): a degenerate polygon with zero area.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// Area of a simple polygon (m², absolute).
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);

/// Area centroid of a simple polygon (m): the centre of its outline, whatever the
/// density of the points it was drawn round. A degenerate polygon (zero area) gives the
/// mean of its vertices; an empty one the origin.
Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon);

/// Whether `p` lies inside the convex counter-clockwise polygon `hull` or within
/// `tolerance` (m) of its interior side. Degenerate hulls (fewer than 3 vertices)
/// contain nothing.
bool insideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p,
                  double tolerance = 0.0);

/// Signed distance of `p` to the boundary of a convex CCW hull: negative inside (m).
/// +infinity for a degenerate hull.
double signedDistanceConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

/// Shape summary of a set of primitive parts taken together.
struct PartSetShape {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m, mean of all points
  /// Principal axes of all points (unit columns, largest spread first).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  /// m, full lengths along `axes`. Axes 0 and 1 are those of the smallest rectangle
  /// holding the points' projection on the plane of the two largest principal axes
  /// (a square plate's principal axes are arbitrary; its edges are not).
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  /// m, the centre of the box spanned by `axes` and `extents` (not the mean: a rim on
  /// one side pulls the mean, not the box).
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();
  /// The set's direction: for sticks only, their mean (upward) direction; otherwise
  /// `normal`.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  /// The surface normal of the set: a single plate's `direction`, else the smallest
  /// principal axis, oriented upward (+z ≥ 0), or toward the sensor for vertical surfaces.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  bool sticks_only = false;
  double area = 0;  ///< m², sum of the parts' areas
  double min_z = 0, max_z = 0;
  int point_count = 0;
};

/// Summary of `ids` (part ids of `scan`). An empty set gives a zero shape.
PartSetShape describeParts(const SegmentedScan& scan, const std::vector<int>& ids);

/// Summary of the scan points `points` (indices into scan.points) taken as one surface,
/// as describeParts gives a set of parts: `area` (m²) is the caller's measure of it, the
/// normal the smallest principal axis (upward, or toward the sensor when vertical), the
/// heights the points' full range. No points give a zero shape.
PartSetShape describePoints(const SegmentedScan& scan, const std::vector<int>& points, double area);

/// Smallest distance (m) from `p` to the points of the parts `ids` (at most
/// `max_points` points per part, evenly strided; then the exact minimum near the best).
double distanceToParts(const SegmentedScan& scan, const Eigen::Vector3d& p,
                       const std::vector<int>& ids, int max_points = 600);

/// The axis-aligned bounds (object frame, m) of the points of parts `ids` (their
/// centroids for parts without points): no point of them is nearer to a point than this
/// box, so a box farther than a tolerance rules the parts out without distanceToParts.
Eigen::AlignedBox3d partsBounds(const SegmentedScan& scan, const std::vector<int>& ids);

/// The distance (m) between two boxes, 0 when they overlap: a lower bound of the gap
/// between any points they hold.
double boundsGap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b);

/// The point of parts `ids` closest to `p` (same sampling as distanceToParts); `p` itself
/// when the parts have no points.
Eigen::Vector3d closestPointOfParts(const SegmentedScan& scan, const Eigen::Vector3d& p,
                                    const std::vector<int>& ids, int max_points = 600);

/// Smallest distance (m) between the point sets of two parts: the recorded relation's
/// min_distance when the segmentation has one, else computed from the points.
double partGap(const SegmentedScan& scan, int a, int b);

/// How two parts touch: the recorded connection when there is a relation, else
/// kDisconnected.
Connection partConnection(const SegmentedScan& scan, int a, int b);

/// True for a straight stick that is a flat strip, a board seen long: its cross-section
/// (extents 1 and 2) at least kFlatStripRatio times as wide as thick, and its area at
/// least kFlatStripMinFill of its rectangle (extents 0 × 1). The segmentation calls a
/// part long for its width a stick, but a strip's two larger sides span a surface (a
/// back cushion, a slat, a narrow wing), with its normal along axes column 2. A leg's or
/// rod's cross-section is round or square (ratio 1; noise thickens it further); a cross
/// or an L of two sticks merged fills a third of its rectangle or less, a board all of
/// it (a disc π/4, a triangle half).
bool isFlatStrip(const PrimitivePart& part);
/// isFlatStrip with other bounds: at least `min_ratio` times as wide as thick, at least
/// `min_fill` of its rectangle filled (a tapered or swept wing fills less than a board).
bool isFlatStrip(const PrimitivePart& part, double min_ratio, double min_fill);
/// isFlatStrip's cross-section and fill, straight or bent: a stick flat across whatever
/// the segmentation says of its bending.
bool isFlatAcross(const PrimitivePart& part, double min_ratio, double min_fill);
inline constexpr double kFlatStripRatio = 3.0;
inline constexpr double kFlatStripMinFill = 0.5;

/// The upper and lower end of a part (m): a stick's representative end with the
/// larger / smaller z; for plates the highest / lowest representative point (the
/// centroid when it has none).
Eigen::Vector3d upperEnd(const PrimitivePart& part);
Eigen::Vector3d lowerEnd(const PrimitivePart& part);

/// Samples of the ground projection of parts `ids`: a `n`×`n` grid over each plate's
/// oriented rectangle (centre `box_center`, axes 0 and 1, extents 0 and 1) and `n`²
/// points along each stick, projected to xy (m).
std::vector<Eigen::Vector2d> groundProjection(const SegmentedScan& scan,
                                              const std::vector<int>& ids, int n = 12);

/// Angle (rad, [0, π/2]) between two undirected directions.
double undirectedAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Angle (rad, [0, π/2]) between a part set's direction and up: for surfaces, the tilt
/// of the surface (0 = horizontal); for sticks, the tilt of the stick (0 = vertical).
double tiltFromUp(const Eigen::Vector3d& direction);

}  // namespace fclass
