#include "engine/parts/point_grid.h"

#include <algorithm>
#include <cmath>

namespace fclass {

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                     double cell)
    : pts_(points), cell_(cell > 0 ? cell : 1e-3) {
  std::vector<int> all;
  if (indices.empty()) {
    all.resize(points.size());
    for (int i = 0; i < static_cast<int>(points.size()); ++i) all[i] = i;
  }
  const std::vector<int>& members = indices.empty() ? all : indices;
  if (members.empty()) return;
  std::vector<Key> keys(members.size());
  for (size_t k = 0; k < members.size(); ++k) keys[k] = keyOf(points[members[k]]);
  Key lo = keys[0], hi = lo;
  for (const Key& key : keys)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], key[a]), hi[a] = std::max(hi[a], key[a]);
  long cells = 1;
  for (int a = 0; a < 3 && cells <= kMaxDenseCells; ++a) cells *= hi[a] - lo[a] + 1;
  const bool dense = cells <= kMaxDenseCells;
  if (dense) {
    dense_min_ = lo;
    for (int a = 0; a < 3; ++a) dense_size_[a] = hi[a] - lo[a] + 1;
    dense_.assign(static_cast<size_t>(cells), -1);
  }
  // Voxels in first-seen order, found through the dense index or the hash; then the
  // points grouped by voxel (a counting sort, stable: input order within a voxel).
  std::vector<int> voxel_of(members.size());
  for (size_t k = 0; k < members.size(); ++k) {
    int* slot;
    if (dense) {
      slot = &dense_[static_cast<size_t>(denseSlot(keys[k]))];
    } else {
      slot = &index_.try_emplace(keys[k], -1).first->second;
    }
    if (*slot < 0) {
      *slot = static_cast<int>(voxels_.size());
      voxels_.push_back(Voxel{keys[k], 0, 0, Eigen::Vector3d::Zero()});
    }
    voxel_of[k] = *slot;
    ++voxels_[*slot].end;  // a count for now
  }
  int offset = 0;
  for (Voxel& v : voxels_) {
    const int count = v.end;
    v.begin = v.end = offset;
    offset += count;
  }
  point_order_.resize(members.size());
  for (size_t k = 0; k < members.size(); ++k) {
    Voxel& v = voxels_[voxel_of[k]];
    point_order_[static_cast<size_t>(v.end++)] = members[k];
    v.centroid += points[members[k]];
  }
  for (Voxel& v : voxels_) v.centroid /= static_cast<double>(v.end - v.begin);
}

PointGrid::Key PointGrid::keyOf(const Eigen::Vector3d& p) const {
  return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
          static_cast<int>(std::floor(p.z() / cell_))};
}

int PointGrid::radiusInCells(double radius) const {
  return std::max(1, static_cast<int>(std::ceil(radius / cell_)));
}

std::vector<int> PointGrid::pointsWithin(const Eigen::Vector3d& p, double radius) const {
  std::vector<int> out;
  forEachPointWithin(p, radius, [&](int i) { out.push_back(i); });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fclass
