// Blobs (paper section 4.2): groups of connected plates whose overall dimensions are all
// similar — the faces of a part with no dominant dimension.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/parts/primitive_part.h"

namespace fclass {

struct BlobOptions {
  /// A group is a blob when its smallest overall dimension is at least this fraction of
  /// its largest (dimensions: horizontal principal extents and the height).
  double min_dimension_ratio = 0.3;
  /// A single deformed plate whose best quadric is a sphere or an ellipsoid, curved that
  /// much (all dimensions similar), is also a blob.
  bool allow_single_deformed = true;
};

/// Connected components of plates (through kConnected relations) that pass the blob test;
/// blob ids are their index. `points` is the object-frame point set the parts index.
std::vector<Blob> findBlobs(const std::vector<PrimitivePart>& parts,
                            const std::vector<PartRelation>& relations,
                            const std::vector<Eigen::Vector3d>& points,
                            const BlobOptions& options = {});

/// Overall dimensions of a point subset in the object frame: principal horizontal
/// extents (x', y' with x' ≥ y') and the height z, trimmed by `trim` at each end.
Eigen::Vector3d uprightExtents(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<int>& indices, double trim = 0.002);

}  // namespace fclass
