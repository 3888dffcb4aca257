// Disjoint sets (union-find) over the ids 0..n-1, for grouping things that touch.
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace fclass {

class DisjointSets {
 public:
  /// n singleton sets, each id its own root.
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  /// The root of `x`'s set (path halving on the way).
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  /// Joins the sets of `a` and `b`; the root of `b`'s set becomes the root of both.
  void unite(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

}  // namespace fclass
