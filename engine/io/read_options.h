// Options shared by every scan reader.
#pragma once

#include <cstddef>
#include <string>

namespace fclass {

struct ReadOptions {
  /// Length unit of the coordinates in the file: "m", "cm" or "mm" (`--units`).
  /// Scans are always returned in metres.
  std::string units = "m";
  /// Files declaring more points than this are rejected before anything is allocated
  /// (a 640×480 frame has 307 200; 20 million is ~240 MB of float xyz).
  std::size_t max_points = 20'000'000;
  /// Process every `stride`-th row and column of the grid (every stride²-th point of an
  /// unorganized scan), 1 to 16 (`--stride`): stride² times fewer points, for speed on
  /// dense frames; thin parts a few pixels wide may be lost.
  int stride = 1;
  /// The coarsest stride accepted (a 640×480 frame becomes 40×30).
  static constexpr int kMaxStride = 16;

  /// False with a one-line reason naming the field, its value and the bound.
  bool IsValid(std::string* why) const;
};

}  // namespace fclass
