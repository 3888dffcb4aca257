// A hashed voxel grid over a point set: neighbourhood queries and voxel occupancy for
// part measurements (area, geodesic length, local roughness, normals).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace fclass {

/// Buckets points (any frame, metres) into cubic voxels of side `cell` (m). Voxels are
/// kept in first-seen order so that every traversal is deterministic.
class PointGrid {
 public:
  using Key = std::array<int, 3>;
  /// A voxel's point indices: a view into the grid's flat index array.
  struct IndexRange {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
    size_t size() const { return static_cast<size_t>(last - first); }
  };

  /// `points`: the point set (not copied; must outlive the grid). `indices`: the subset
  /// to bucket (all points when empty). `cell` > 0.
  PointGrid(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
            double cell);

  double cell() const { return cell_; }
  int voxelCount() const { return static_cast<int>(voxels_.size()); }
  /// Point indices (into the point set) of voxel `v`, in input order.
  IndexRange voxelPoints(int v) const {
    return {point_order_.data() + voxels_[v].begin, point_order_.data() + voxels_[v].end};
  }
  const Key& voxelKey(int v) const { return voxels_[v].key; }
  /// Mean of the voxel's points.
  const Eigen::Vector3d& voxelCentroid(int v) const { return voxels_[v].centroid; }
  /// Index of the voxel with `key`, or -1.
  int find(const Key& key) const {
    if (!dense_.empty()) {
      const long slot = denseSlot(key);
      return slot < 0 ? -1 : dense_[static_cast<size_t>(slot)];
    }
    auto it = index_.find(key);
    return it == index_.end() ? -1 : it->second;
  }
  Key keyOf(const Eigen::Vector3d& p) const;
  /// Calls visit(w) for every occupied voxel w of the 3×3×3 block around voxel v
  /// (excluding v), in the block's scan order (dx, then dy, then dz; not by index).
  template <class Visit>
  void forEachNeighbourVoxel(int v, Visit visit) const {
    const Key& k = voxels_[v].key;
    if (dense_.empty()) {
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            if (!dx && !dy && !dz) continue;
            const int w = find({k[0] + dx, k[1] + dy, k[2] + dz});
            if (w >= 0) visit(w);
          }
      return;
    }
    // Straight from the dense index: v's own coordinates once, then a bounds check per
    // axis instead of a full lookup per cell.
    const int x = k[0] - dense_min_[0], y = k[1] - dense_min_[1], z = k[2] - dense_min_[2];
    const long sy = dense_size_[2], sx = static_cast<long>(dense_size_[1]) * sy;
    for (int dx = -1; dx <= 1; ++dx) {
      if (x + dx < 0 || x + dx >= dense_size_[0]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        if (y + dy < 0 || y + dy >= dense_size_[1]) continue;
        const long row = (x + dx) * sx + (y + dy) * sy;
        for (int dz = -1; dz <= 1; ++dz) {
          if ((!dx && !dy && !dz) || z + dz < 0 || z + dz >= dense_size_[2]) continue;
          const int w = dense_[static_cast<size_t>(row + z + dz)];
          if (w >= 0) visit(w);
        }
      }
    }
  }
  /// Point indices within `radius` (m) of p; radius ≤ cell·r_cells searches r_cells
  /// voxels around p's voxel. Ascending index order.
  std::vector<int> pointsWithin(const Eigen::Vector3d& p, double radius) const;
  /// Calls visit(i) for every point index i within `radius` (m) of p, voxel by voxel in
  /// scan order of the search block (not sorted): for counts and sums that need no order.
  template <class Visit>
  void forEachPointWithin(const Eigen::Vector3d& p, double radius, Visit visit) const {
    const Key k = keyOf(p);
    const int r = radiusInCells(radius);
    const double r2 = radius * radius;
    // A voxel whose cube lies farther than `radius` (plus a rounding margin: a point's
    // key comes from a floating-point division) holds no point within it. The squared
    // distances along each axis from p to the block's cells, once per query.
    const double reach = radius + 1e-6 * cell_;
    const double reach2 = reach * reach;
    const int side = 2 * r + 1;
    double local[3 * 9];  // blocks up to 9 cells a side; wider ones on the heap
    std::vector<double> wide(side > 9 ? 3 * side : 0);
    double* const gap2 = side > 9 ? wide.data() : local;
    for (int a = 0; a < 3; ++a)
      for (int d = -r; d <= r; ++d) {
        const double lo = (k[a] + d) * cell_, hi = lo + cell_;
        const double x = p[a];
        const double g = x < lo ? lo - x : x > hi ? x - hi : 0.0;
        gap2[a * side + d + r] = g * g;
      }
    const bool dense = !dense_.empty();
    const long sz = dense_size_[2], sy = static_cast<long>(dense_size_[1]) * sz;
    for (int dx = -r; dx <= r; ++dx) {
      const double gx = gap2[dx + r];
      if (gx > reach2) continue;
      const int x = k[0] + dx - dense_min_[0];
      if (dense && (x < 0 || x >= dense_size_[0])) continue;
      for (int dy = -r; dy <= r; ++dy) {
        const double gxy = gx + gap2[side + dy + r];
        if (gxy > reach2) continue;
        const int y = k[1] + dy - dense_min_[1];
        if (dense && (y < 0 || y >= dense_size_[1])) continue;
        for (int dz = -r; dz <= r; ++dz) {
          if (gxy + gap2[2 * side + dz + r] > reach2) continue;
          int v;
          if (dense) {
            const int z = k[2] + dz - dense_min_[2];
            if (z < 0 || z >= dense_size_[2]) continue;
            v = dense_[static_cast<size_t>(x * sy + y * sz + z)];
          } else {
            v = find({k[0] + dx, k[1] + dy, k[2] + dz});
          }
          if (v < 0) continue;
          for (int i : voxelPoints(v))
            if ((pts_[i] - p).squaredNorm() <= r2) visit(i);
        }
      }
    }
  }

 private:
  struct Voxel {
    Key key;
    int begin = 0, end = 0;  // range of point_order_
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return (static_cast<size_t>(k[0]) * 73856093u) ^ (static_cast<size_t>(k[1]) * 19349663u) ^
             (static_cast<size_t>(k[2]) * 83492791u);
    }
  };
  /// Voxels searched either side of a query point's voxel for `radius` (m): at least 1.
  int radiusInCells(double radius) const;
  /// Index into dense_ of `key`, or -1 outside the occupied keys' bounding box.
  long denseSlot(const Key& key) const {
    long slot = 0;
    for (int a = 0; a < 3; ++a) {
      const int k = key[a] - dense_min_[a];
      if (k < 0 || k >= dense_size_[a]) return -1;
      slot = slot * dense_size_[a] + k;
    }
    return slot;
  }

  const std::vector<Eigen::Vector3d>& pts_;
  double cell_;
  std::vector<Voxel> voxels_;
  /// The bucketed point indices grouped by voxel, in input order within each voxel.
  std::vector<int> point_order_;
  std::unordered_map<Key, int, KeyHash> index_;
  /// Voxel index per cell of the occupied keys' bounding box (-1: empty), built when
  /// that box holds at most kMaxDenseCells cells: lookups without hashing.
  std::vector<int> dense_;
  Key dense_min_{0, 0, 0}, dense_size_{0, 0, 0};
  static constexpr long kMaxDenseCells = 1L << 20;
};

}  // namespace fclass
