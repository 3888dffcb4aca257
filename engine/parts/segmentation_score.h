// Scoring a segmentation against truth labels (over- and under-segmentation), after
// Hoover et al., "An experimental comparison of range image segmentation algorithms"
// (PAMI 1996): with overlap O(t, p) = points in truth segment t and predicted part p,
//  - correct:   one p with O ≥ τ|t| and O ≥ τ|p|;
//  - over:      t split into ≥ 2 parts p, each with O ≥ τ|p|, together covering ≥ τ|t|;
//  - under:     one p covering ≥ 2 segments t, each with O ≥ τ|t|, together ≥ τ|p|;
//  - missed:    a truth segment in none of the above.
// Sizes count only points that were segmented (object and clutter clusters), so ground
// and background pixels play no role; points left out of every part count in |t|.
#pragma once

#include <cstdint>
#include <vector>

namespace fclass {

struct SegmentationScoreOptions {
  double tolerance = 0.7;       ///< τ in (0.5, 1]
  int min_segment_points = 50;  ///< smaller truth segments are ignored (too few to judge)
};

struct SegmentationScore {
  int truth_segments = 0;  ///< truth segments with at least min_segment_points
  int parts = 0;           ///< predicted parts overlapping them
  int correct = 0, over = 0, under = 0, missed = 0;  ///< truth segments in each category
  double overRate() const { return truth_segments ? double(over) / truth_segments : 0.0; }
  double underRate() const { return truth_segments ? double(under) / truth_segments : 0.0; }
  double correctRate() const { return truth_segments ? double(correct) / truth_segments : 0.0; }
  double missedRate() const { return truth_segments ? double(missed) / truth_segments : 0.0; }
};

/// `truth[i]`, `predicted[i]` for each evaluated point i (truth -1: no label, ignored;
/// predicted -1: the point is in no part). Same length.
SegmentationScore scoreSegmentation(const std::vector<std::int32_t>& truth,
                                    const std::vector<int>& predicted,
                                    const SegmentationScoreOptions& options = {});

}  // namespace fclass
