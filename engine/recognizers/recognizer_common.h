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

/// n choose k as a double (for n_h estimates).
inline double choose(int n, int k) {
  if (k < 0 || k > n) return 0;
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace fclass
