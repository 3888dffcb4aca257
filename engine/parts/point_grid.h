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
    const auto keep_slab = [](int) { return true; };
    const auto keep_row = [](int, int) { return true; };
    forEachVoxelInBlock(
        voxels_[v].key, 1, keep_slab, keep_row,
        [](int dx, int dy, int dz) { return dx || dy || dz; }, visit);
  }
  /// Point indices within `radius` (m) of p; radius ≤ cell·r_cells searches r_cells
  /// voxels around p's voxel. Ascending index order.
  std::vector<int> pointsWithin(const Eigen::Vector3d& p, double radius) const;
  /// Calls visit(i) for every point index i within `radius` (m) of p, voxel by voxel in
  /// scan order of the search block (not sorted): for counts and sums that need no order.
  template <class Visit>
  void forEachPointWithin(const Eigen::Vector3d& p, double radius, Visit visit) const {
    const double r2 = radius * radius;
    forEachVoxelNear(p, radius, [&](int v) {
      for (int i : voxelPoints(v))
        if ((pts_[i] - p).squaredNorm() <= r2) visit(i);
    });
  }
  /// The number of points within `radius` (m) of p whose offset d = point − p (m) also
  /// passes keep(d) (0 or 1): forEachPointWithin's count with that test in its visit,
  /// the two tests combined as integers so that no branch is mispredicted.
  template <class Keep>
  int countPointsWithin(const Eigen::Vector3d& p, double radius, Keep keep) const {
    const double r2 = radius * radius;
    int count = 0;
    forEachVoxelNear(p, radius, [&](int v) {
      for (int i : voxelPoints(v)) {
        const Eigen::Vector3d d = pts_[i] - p;
        count += static_cast<int>(d.squaredNorm() <= r2) & keep(d);
      }
    });
    return count;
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
  /// Calls visit(v) for every occupied voxel v that may hold a point within `radius` (m)
  /// of p, in scan order of the search block around p's voxel.
  template <class Visit>
  void forEachVoxelNear(const Eigen::Vector3d& p, double radius, Visit visit) const {
    const Key k = keyOf(p);
    const int r = radiusInCells(radius);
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
    forEachVoxelInBlock(
        k, r, [&](int dx) { return gap2[dx + r] <= reach2; },
        [&](int dx, int dy) { return gap2[dx + r] + gap2[side + dy + r] <= reach2; },
        [&](int dx, int dy, int dz) {
          return gap2[dx + r] + gap2[side + dy + r] + gap2[2 * side + dz + r] <= reach2;
        },
        visit);
  }
  /// The block walk both queries share: calls visit(w) for every occupied voxel w whose
  /// key is centre + (dx, dy, dz) with |dx|, |dy|, |dz| ≤ r, in scan order (dx, then dy,
  /// then dz), skipping the offsets that keep_slab(dx), keep_row(dx, dy) or
  /// keep_cell(dx, dy, dz) reject (tests cheaper than a lookup, outermost first). With
  /// the dense index: centre's coordinates once, a bounds check per axis, no hashing.
  template <class KeepSlab, class KeepRow, class KeepCell, class Visit>
  void forEachVoxelInBlock(const Key& centre, int r, KeepSlab keep_slab, KeepRow keep_row,
                           KeepCell keep_cell, Visit visit) const {
    if (dense_.empty())
      walkBlock<false>(centre, r, keep_slab, keep_row, keep_cell, visit);
    else
      walkBlock<true>(centre, r, keep_slab, keep_row, keep_cell, visit);
  }
  /// forEachVoxelInBlock with the index kind fixed at compile time: chosen once per walk,
  /// not tested per cell.
  template <bool kDense, class KeepSlab, class KeepRow, class KeepCell, class Visit>
  void walkBlock(const Key& centre, int r, KeepSlab& keep_slab, KeepRow& keep_row,
                 KeepCell& keep_cell, Visit& visit) const {
    const long sz = dense_size_[2], sy = static_cast<long>(dense_size_[1]) * sz;
    for (int dx = -r; dx <= r; ++dx) {
      if (!keep_slab(dx)) continue;
      const int x = centre[0] + dx - dense_min_[0];
      if (kDense && (x < 0 || x >= dense_size_[0])) continue;
      for (int dy = -r; dy <= r; ++dy) {
        if (!keep_row(dx, dy)) continue;
        const int y = centre[1] + dy - dense_min_[1];
        if (kDense && (y < 0 || y >= dense_size_[1])) continue;
        const long row = x * sy + y * sz;
        for (int dz = -r; dz <= r; ++dz) {
          if (!keep_cell(dx, dy, dz)) continue;
          int w;
          if constexpr (kDense) {
            const int z = centre[2] + dz - dense_min_[2];
            if (z < 0 || z >= dense_size_[2]) continue;
            w = dense_[static_cast<size_t>(row + z)];
          } else {
            w = find({centre[0] + dx, centre[1] + dy, centre[2] + dz});
          }
          if (w >= 0) visit(w);
        }
      }
    }
  }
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
