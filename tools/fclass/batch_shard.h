// `--shard I/N` of `fclass batch`: one of N disjoint parts of a manifest, for running a
// large manifest as N jobs (a Slurm job array, a Kubernetes indexed Job).
#pragma once

#include <cstddef>
#include <string>

namespace fclass::cli {

struct BatchShard {
  int index = 1;  ///< I, 1-based
  int count = 1;  ///< N; 1 = the whole manifest

  /// Whether data row `row` (0-based, manifest order) belongs to this shard: every N-th
  /// row starting at row I − 1, so the split depends only on the manifest's order.
  bool contains(std::size_t row) const {
    return row % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1);
  }
  bool whole() const { return count == 1; }
  /// "I/N".
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "I/N" with 1 <= I <= N. Throws InputError naming the value and the bound.
BatchShard parseBatchShard(const std::string& text);

}  // namespace fclass::cli
