// Primitive shape parts (paper section 4.1) and their pairwise relations.
//
// Frame: the *object frame* of a SegmentedScan: origin on the support plane, +z up
// (the support plane's normal, on the sensor's side), metres. x and y span the plane.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace fclass {

enum class PartKind { kStick, kPlate };

/// "stick" or "plate".
inline const char* partKindName(PartKind k) { return k == PartKind::kStick ? "stick" : "plate"; }

/// Which quadric describes a part's points best (paper: cylinders, ellipsoids, cones).
enum class QuadricType { kNone, kPlane, kCylinder, kCone, kSphere, kEllipsoid };

/// "none", "plane", "cylinder", "cone", "sphere" or "ellipsoid".
inline const char* quadricTypeName(QuadricType t) {
  switch (t) {
    case QuadricType::kPlane:
      return "plane";
    case QuadricType::kCylinder:
      return "cylinder";
    case QuadricType::kCone:
      return "cone";
    case QuadricType::kSphere:
      return "sphere";
    case QuadricType::kEllipsoid:
      return "ellipsoid";
    case QuadricType::kNone:
      break;
  }
  return "none";
}

struct QuadricFit {
  QuadricType type = QuadricType::kNone;
  double residual_rms = 0;                           ///< m, rms point distance to the surface
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m, a point on the axis / the centre
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit; cylinder/cone axis, plane normal
  double radius = 0;      ///< m; cylinder/sphere radius (cone: at center)
  double half_angle = 0;  ///< rad; cone only
  /// Ellipsoid only: semi-axis lengths (m) along the columns of `rotation` (unit).
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// Selection score: max(residual_rms, noise floor) × (1 + penalty × extra parameters);
  /// the smallest wins (see quadric_fit.h).
  double score = 0;
};

/// A stick (one dimension much larger than the others) or a plate (two similar, one
/// much smaller), proper or deformed.
struct PrimitivePart {
  int id = -1;  ///< index in SegmentedScan::parts
  PartKind kind = PartKind::kPlate;
  bool deformed = false;           ///< bent stick / curved plate
  std::vector<int> point_indices;  ///< into SegmentedScan::points

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m, mass centre of the points
  /// Principal directions (unit columns), the largest extent first; column 2 is the
  /// plate normal for plates.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();  ///< m, full lengths along `axes`
  /// Plates: unit surface normal oriented toward the sensor. Sticks: the unit stick
  /// direction (axes.col(0)) oriented upward (+z) when not horizontal.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double area = 0;       ///< m², visible surface area
  double length = 0;     ///< m; sticks: along the (possibly bent) axis; plates: extents(0)
  double thickness = 0;  ///< m; sticks: diameter estimate; plates: extents(2)
  /// Deformation level: rms distance to the best plane (plates) or line (sticks),
  /// divided by the largest extent. 0 = proper.
  double deformation = 0;
  /// +1 convex toward the sensor (a cylinder's outside), -1 concave (its inside), 0 flat.
  int convexity = 0;
  QuadricFit quadric;
  /// Stick: {end, middle, end}. Plate: 3 corners of the oriented bounding rectangle.
  /// Deformed plate: 9 points — 4 corners, 4 edge midpoints, centre of mass (paper fig. 6).
  std::vector<Eigen::Vector3d> representative_points;
  double min_z = 0, max_z = 0;  ///< m, height range above the support plane
  /// Centre of the oriented bounding box spanned by `axes` and `extents` (m).
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();
  /// Elongation used for the stick/plate decision: max(extents(0)/extents(1), L²/area)
  /// with L the geodesic length over the surface (dimensionless, ≥ 1).
  double elongation = 1;
  /// m; local surface roughness (median rms of small patches to their planes): the
  /// sensor noise level seen on this part.
  double roughness = 0;
};

/// How two parts meet in the range image (paper section 4.1).
enum class Connection {
  kConnected,     ///< surfaces continue into each other along the shared boundary
  kOccluded,      ///< a depth jump: one passes behind the other; may touch, unseen
  kDisconnected,  ///< not adjacent, or adjacent across a real gap
};

/// "connected", "occluded" or "disconnected".
inline const char* connectionName(Connection c) {
  return c == Connection::kConnected  ? "connected"
         : c == Connection::kOccluded ? "occluded"
                                      : "disconnected";
}

struct PartRelation {
  int a = -1, b = -1;  ///< part ids, a < b
  Connection connection = Connection::kDisconnected;
  double angle = 0;         ///< rad, between the parts' `direction`s, in [0, π/2]
  double min_distance = 0;  ///< m, closest points of the two parts
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();  ///< m, midpoint of the closest pair
  int boundary_length = 0;  ///< pixels/points on the shared boundary (0 if not adjacent)
};

/// A group of plates forming a part whose dimensions are all similar (mid level).
struct Blob {
  int id = -1;
  std::vector<int> parts;                              ///< part ids
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();   ///< m, along object-frame axes of its OBB
  double min_z = 0, max_z = 0;                         ///< m
};

/// A concavity: a convex (outer) and a concave (inner) deformed plate in occlusion,
/// or a single cylindrical part, with the fitted aperture (mid level, section 4.2).
struct Container {
  int id = -1;
  std::vector<int> parts;  ///< part ids: {outer, inner} or {cylinder}
  Eigen::Vector3d aperture_center = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d aperture_normal =
      Eigen::Vector3d::UnitZ();  ///< unit, pointing out of the opening
  double aperture_radius = 0;    ///< m
  bool aperture_found = false;   ///< false: closed top / no opening seen
  double height = 0;             ///< m, along the axis
  double outer_radius = 0;       ///< m
  double capacity = 0;           ///< m³, estimated inner volume
};

}  // namespace fclass
