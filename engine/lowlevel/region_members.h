// The points of each region of a per-point labelling, for the passes that cut regions.
#pragma once

#include <algorithm>
#include <map>
#include <vector>

namespace fclass {

struct RegionMembers {
  std::map<int, std::vector<int>> points;  ///< region id -> its point indices, ascending
  int next_id = 0;                         ///< one above the largest id: the first free one
};

/// Groups the point indices of `label` (a region id ≥ 0, or -1 for none) by region.
inline RegionMembers regionMembers(const std::vector<int>& label) {
  RegionMembers out;
  for (int i = 0; i < static_cast<int>(label.size()); ++i)
    if (label[i] >= 0) {
      out.points[label[i]].push_back(i);
      out.next_id = std::max(out.next_id, label[i] + 1);
    }
  return out;
}

}  // namespace fclass
