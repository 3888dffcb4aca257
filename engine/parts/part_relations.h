// Pairwise relations between primitive parts (paper section 3.2: "the nature of the
// connections and the relative orientation"): connection type from the region graph,
// angle between directions, closest distance and contact point.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/parts/primitive_part.h"

namespace fclass {

struct RelationOptions {
  /// Parts of different clusters are related only when closer than this (m); parts of
  /// the same cluster are always related.
  double cross_cluster_distance = 0.02;
  /// Closest-pair search uses at most this many points per part (deterministic stride),
  /// then refines around the best pair with all points.
  int max_points = 400;
};

/// Closest pair between the point sets of two parts: distance (m) and the two points.
struct ClosestPair {
  double distance = 0;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
};
ClosestPair closestPair(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& a,
                        const std::vector<int>& b, int max_points = 400);

/// Axis-aligned bounding box (scan frame, m) of the points `points[i]` for i in a non-empty
/// index list. Its squared gap to a point bounds the squared distance to every point in
/// the box from below, also after rounding (rounded subtraction is monotone).
struct IndexedPointBox {
  IndexedPointBox(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices);
  /// Squared distance (m²) from q to the box; 0 inside.
  double squaredGapTo(const Eigen::Vector3d& q) const {
    return (lo - q).cwiseMax(q - hi).cwiseMax(0.0).squaredNorm();
  }
  Eigen::Vector3d lo, hi;
};

/// The relation of parts `a` and `b` (a.id < b.id expected; swapped otherwise) with the
/// given connection and shared boundary length. `points` is the SegmentedScan point set.
PartRelation relateParts(const PrimitivePart& a, const PrimitivePart& b,
                         const std::vector<Eigen::Vector3d>& points, Connection connection,
                         int boundary_length, int max_points = 400);

/// Angle (rad, [0, π/2]) between two undirected unit directions.
double directionAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace fclass
