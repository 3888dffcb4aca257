#include "engine/parts/segmentation_score.h"

#include <algorithm>
#include <map>
#include <set>

namespace fclass {

SegmentationScore scoreSegmentation(const std::vector<std::int32_t>& truth,
                                    const std::vector<int>& predicted,
                                    const SegmentationScoreOptions& o) {
  SegmentationScore s;
  std::map<int, int> t_size, p_size;
  std::map<std::pair<int, int>, int> overlap;
  const size_t n = std::min(truth.size(), predicted.size());
  for (size_t i = 0; i < n; ++i) {
    if (truth[i] < 0) continue;
    ++t_size[truth[i]];
    if (predicted[i] < 0) continue;
    ++p_size[predicted[i]];
    ++overlap[{truth[i], predicted[i]}];
  }
  std::set<int> segments;
  for (const auto& [t, size] : t_size)
    if (size >= o.min_segment_points) segments.insert(t);
  s.truth_segments = static_cast<int>(segments.size());
  std::set<int> parts_seen;
  for (const auto& [key, count] : overlap)
    if (segments.count(key.first)) parts_seen.insert(key.second);
  s.parts = static_cast<int>(parts_seen.size());
  const double tau = o.tolerance;
  // Under-segmentation: parts that take ≥ 2 segments almost whole.
  std::set<int> under;
  for (const auto& [p, psize] : p_size) {
    std::vector<int> taken;
    int covered = 0;
    for (int t : segments) {
      auto it = overlap.find({t, p});
      if (it != overlap.end() && it->second >= tau * t_size[t]) {
        taken.push_back(t);
        covered += it->second;
      }
    }
    if (taken.size() >= 2 && covered >= tau * psize) under.insert(taken.begin(), taken.end());
  }
  for (int t : segments) {
    const int tsize = t_size[t];
    bool correct = false;
    int over_parts = 0, over_cover = 0;
    for (const auto& [p, psize] : p_size) {
      auto it = overlap.find({t, p});
      if (it == overlap.end()) continue;
      const int ov = it->second;
      if (ov >= tau * tsize && ov >= tau * psize) correct = true;
      if (ov >= tau * psize) {
        ++over_parts;
        over_cover += ov;
      }
    }
    if (correct) {
      ++s.correct;
    } else if (over_parts >= 2 && over_cover >= tau * tsize) {
      ++s.over;
    } else if (under.count(t)) {
      ++s.under;
    } else {
      ++s.missed;
    }
  }
  return s;
}

}  // namespace fclass
