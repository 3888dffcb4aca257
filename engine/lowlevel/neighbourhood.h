// Which scan points are neighbours: grid windows on organized scans, k nearest
// neighbours on unorganized ones. Every low-level stage that walks neighbours (object
// isolation, edges, region growing, the region graph) goes through this one type.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdlib>
#include <vector>

#include "engine/io/scan.h"

namespace fclass {

class Neighbourhood {
 public:
  /// Grid neighbourhood of an organized scan (the scan must outlive this object).
  static Neighbourhood grid(const Scan& scan);
  /// The `k_store` nearest valid neighbours of every valid point (PCL kd-tree), for
  /// unorganized scans, sorted by distance (ties by index); forEach and forEachDirect
  /// walk the first `k_graph` of them, forEachNearest up to k_store.
  static Neighbourhood knn(const Scan& scan, int k_store, int k_graph);

  bool organized() const { return organized_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return n_; }

  /// Calls f(j, steps) for every valid neighbour j of valid point i: on grids the
  /// points within a (2·window+1)² window (steps = Chebyshev pixel distance), on k-NN
  /// graphs the k nearest neighbours (steps = 1; `window` is ignored).
  template <typename F>
  void forEach(int i, int window, F&& f) const {
    if (organized_) {
      const int u = i % width_, v = i / width_;
      const int v0 = v - window < 0 ? 0 : v - window;
      const int v1 = v + window >= height_ ? height_ - 1 : v + window;
      const int u0 = u - window < 0 ? 0 : u - window;
      const int u1 = u + window >= width_ ? width_ - 1 : u + window;
      for (int vv = v0; vv <= v1; ++vv) {
        for (int uu = u0; uu <= u1; ++uu) {
          const int j = vv * width_ + uu;
          if (j == i || !valid_[j]) continue;
          const int du = std::abs(uu - u), dv = std::abs(vv - v);
          f(j, du > dv ? du : dv);
        }
      }
    } else {
      const int end = std::min(offsets_[i + 1], offsets_[i] + k_graph_);
      for (int k = offsets_[i]; k < end; ++k) f(indices_[k], 1);
    }
  }

  /// Like forEach, but on grids only the neighbours after i in raster order, so that
  /// walking every point visits each unordered grid pair once. On k-NN graphs (not
  /// symmetric) every neighbour is visited: each pair at least once.
  template <typename F>
  void forEachForward(int i, int window, F&& f) const {
    if (!organized_) {
      forEach(i, window, f);
      return;
    }
    const int u = i % width_, v = i / width_;
    const int u0 = u - window < 0 ? 0 : u - window;
    const int u1 = u + window >= width_ ? width_ - 1 : u + window;
    const int v1 = v + window >= height_ ? height_ - 1 : v + window;
    for (int uu = u + 1; uu <= u1; ++uu)
      if (valid_[i + uu - u]) f(i + uu - u, uu - u);
    for (int vv = v + 1; vv <= v1; ++vv) {
      const int dv = vv - v;
      for (int uu = u0; uu <= u1; ++uu) {
        const int j = vv * width_ + uu;
        if (!valid_[j]) continue;
        const int du = std::abs(uu - u);
        f(j, du > dv ? du : dv);
      }
    }
  }

  /// k-NN graphs only: the up to `k` nearest neighbours of i, nearest first.
  template <typename F>
  void forEachNearest(int i, int k, F&& f) const {
    const int end = std::min(offsets_[i + 1], offsets_[i] + k);
    for (int m = offsets_[i]; m < end; ++m) f(indices_[m]);
  }

  /// The 4-connected grid neighbours (organized) or the k-NN (unorganized) of i.
  template <typename F>
  void forEachDirect(int i, F&& f) const {
    if (organized_) {
      const int u = i % width_, v = i / width_;
      if (u > 0 && valid_[i - 1]) f(i - 1, 1);
      if (u + 1 < width_ && valid_[i + 1]) f(i + 1, 1);
      if (v > 0 && valid_[i - width_]) f(i - width_, 1);
      if (v + 1 < height_ && valid_[i + width_]) f(i + width_, 1);
    } else {
      const int end = std::min(offsets_[i + 1], offsets_[i] + k_graph_);
      for (int k = offsets_[i]; k < end; ++k) f(indices_[k], 1);
    }
  }

  /// Median distance (m) of a point to its nearest neighbour (k-NN graphs), 0 on grids.
  double medianSpacing() const { return median_spacing_; }

  /// Valid (non-hole) flags, one per scan point.
  const std::vector<char>& valid() const { return valid_; }

 private:
  bool organized_ = false;
  int width_ = 0, height_ = 0;
  int k_graph_ = 0;
  std::size_t n_ = 0;
  std::vector<int> offsets_, indices_;
  std::vector<char> valid_;
  double median_spacing_ = 0;
};

/// Grows one connected component from `seed` over direct neighbours (forEachDirect),
/// breadth first: `take(j, i)` is asked for each neighbour j of a member i and adds j
/// when it returns true (it must mark j, so that no point is taken twice). `*members`
/// ends with the component in visiting order, seed first (the caller marks the seed).
template <typename Take>
void growComponent(const Neighbourhood& neighbours, int seed, std::vector<int>* members,
                   Take&& take) {
  members->assign(1, seed);
  for (std::size_t head = 0; head < members->size(); ++head) {
    const int i = (*members)[head];
    neighbours.forEachDirect(i, [&](int j, int) {
      if (take(j, i)) members->push_back(j);
    });
  }
}

/// Distance of every point from the sensor origin (m); NaN for holes.
std::vector<float> pointRanges(const Scan& scan);

/// Depth-relative threshold base + factor · range² (m), the noise model of
/// triangulating range sensors (σ ∝ range²).
inline double depthThreshold(double base, double factor, double range) {
  return base + factor * range * range;
}

/// Calls fn(j) for each side neighbour j (left, right, below, above: up to four) of
/// index i on a row-major grid `width` × `height`.
template <class Fn>
void forEachSideNeighbour(int i, int width, int height, Fn&& fn) {
  const int u = i % width, v = i / width;
  if (u + 1 < width) fn(i + 1);
  if (u > 0) fn(i - 1);
  if (v + 1 < height) fn(i + width);
  if (v > 0) fn(i - width);
}

}  // namespace fclass
