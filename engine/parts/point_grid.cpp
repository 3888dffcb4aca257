#include "engine/parts/point_grid.h"

#include <algorithm>
#include <cmath>

namespace fclass {

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                     double cell)
    : pts_(points), cell_(cell > 0 ? cell : 1e-3) {
  auto add = [&](int i) {
    const Key k = keyOf(points[i]);
    auto it = index_.find(k);
    int v;
    if (it == index_.end()) {
      v = static_cast<int>(voxels_.size());
      index_.emplace(k, v);
      voxels_.push_back(Voxel{k, {}, Eigen::Vector3d::Zero()});
    } else {
      v = it->second;
    }
    voxels_[v].points.push_back(i);
    voxels_[v].centroid += points[i];
  };
  if (indices.empty()) {
    for (int i = 0; i < static_cast<int>(points.size()); ++i) add(i);
  } else {
    for (int i : indices) add(i);
  }
  for (Voxel& v : voxels_) v.centroid /= static_cast<double>(v.points.size());
  if (voxels_.empty()) return;
  Key lo = voxels_[0].key, hi = lo;
  for (const Voxel& v : voxels_)
    for (int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], v.key[a]), hi[a] = std::max(hi[a], v.key[a]);
  long cells = 1;
  for (int a = 0; a < 3; ++a) {
    dense_size_[a] = hi[a] - lo[a] + 1;
    cells *= dense_size_[a];
    if (cells > kMaxDenseCells) return;
  }
  dense_min_ = lo;
  dense_.assign(static_cast<size_t>(cells), -1);
  for (size_t v = 0; v < voxels_.size(); ++v)
    dense_[static_cast<size_t>(denseSlot(voxels_[v].key))] = static_cast<int>(v);
}

PointGrid::Key PointGrid::keyOf(const Eigen::Vector3d& p) const {
  return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
          static_cast<int>(std::floor(p.z() / cell_))};
}

std::vector<int> PointGrid::neighbourVoxels(int v) const {
  std::vector<int> out;
  const Key& k = voxels_[v].key;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (!dx && !dy && !dz) continue;
        const int n = find({k[0] + dx, k[1] + dy, k[2] + dz});
        if (n >= 0) out.push_back(n);
      }
  std::sort(out.begin(), out.end());
  return out;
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
