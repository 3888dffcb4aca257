// Small helpers shared by the recognizer files.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "engine/recognizers/hypothesis_builder.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Whether the sorted-or-not id lists share an element.
inline bool sharesPart(const std::vector<int>& a, const std::vector<int>& b) {
  for (int x : a)
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  return false;
}

inline bool contains(const std::vector<int>& a, int x) {
  return std::find(a.begin(), a.end(), x) != a.end();
}

/// "[3,5,7]" for messages.
inline std::string idList(const std::vector<int>& ids) {
  std::string s = "[";
  for (size_t i = 0; i < ids.size(); ++i) s += (i ? "," : "") + std::to_string(ids[i]);
  return s + "]";
}

/// Calls `fn(pattern, rank, relative_prior)` for each of the call's patterns whose
/// realization is `realization`.
template <typename Fn>
void forPatterns(const RecognizerCall& call, const std::string& realization, Fn&& fn) {
  const std::vector<double> priors = relativePriors(call.patterns);
  for (size_t r = 0; r < call.patterns.size(); ++r)
    if (call.patterns[r]->realization == realization) fn(*call.patterns[r], int(r), priors[r]);
}

/// Whether any of the call's patterns uses `realization`.
inline bool usesRealization(const RecognizerCall& call, const std::string& realization) {
  for (const DesignPattern* p : call.patterns)
    if (p->realization == realization) return true;
  return false;
}

/// m: how high above the support plane a lower end at `bottom` (object frame, m) may
/// lie and still stand on the plane. The class's `ground_gap` counts from where the
/// scan stops showing anything: points in the plane's band were removed with it
/// (SegmentedScan::removedHeightAt), so a leg's visible foot ends that high, more at a
/// longer range.
inline double groundGapAt(const RecognizerCall& call, const Eigen::Vector3d& bottom) {
  return call.params.number("ground_gap") + call.scan.removedHeightAt(bottom);
}

/// groundGapAt for a part's lowest height (at its centroid's range).
inline double groundGapAt(const RecognizerCall& call, const PrimitivePart& part) {
  return groundGapAt(call, Eigen::Vector3d(part.centroid.x(), part.centroid.y(), part.min_z));
}

/// "at most ground_gap 0.050 m + 0.034 m removed with the plane" for messages (without
/// the second term when nothing was removed).
inline std::string groundGapText(const RecognizerCall& call, const Eigen::Vector3d& bottom) {
  const double removed = call.scan.removedHeightAt(bottom);
  std::string s =
      "at most ground_gap " + formatSi(call.params.number("ground_gap"), Dimension::kLength);
  if (removed > 0) s += " + " + formatSi(removed, Dimension::kLength) + " removed with the plane";
  return s;
}

/// n choose k as a double (for n_h estimates).
inline double choose(int n, int k) {
  if (k < 0 || k > n) return 0;
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace fclass
