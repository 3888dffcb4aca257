#include "engine/recognizers/recognizer.h"

#include <algorithm>
#include <cmath>

namespace fclass {

const Cue* CueSet::find(const std::string& id) const {
  for (const Cue& c : cues_)
    if (c.id == id) return &c;
  return nullptr;
}

double expectedWork(const ComponentSpec& spec, const CueSet& cues) {
  double w = spec.cost;
  for (const std::string& id : spec.cues_read)
    if (!cues.has(id)) w *= 2.0;
  return w;
}

std::vector<const DesignPattern*> selectPatterns(const DesignPatternSet& set,
                                                 const std::vector<std::string>& names) {
  std::vector<const DesignPattern*> out;
  for (const DesignPattern& p : set.patterns)
    if (names.empty() || std::find(names.begin(), names.end(), p.name) != names.end())
      out.push_back(&p);
  return out;
}

std::vector<Hypothesis> finishHypotheses(std::vector<Hypothesis> all) {
  std::vector<Hypothesis> accepted, rejected;
  for (Hypothesis& h : all) (h.accepted() ? accepted : rejected).push_back(std::move(h));
  std::stable_sort(accepted.begin(), accepted.end(), [](const Hypothesis& a, const Hypothesis& b) {
    if (a.grade != b.grade) return a.grade > b.grade;
    if (a.pattern_rank != b.pattern_rank) return a.pattern_rank < b.pattern_rank;
    return a.primitives < b.primitives;
  });
  if (accepted.size() > kMaxAcceptedHypotheses) accepted.resize(kMaxAcceptedHypotheses);
  if (rejected.size() > kMaxRejectedHypotheses) rejected.resize(kMaxRejectedHypotheses);
  for (Hypothesis& h : rejected) accepted.push_back(std::move(h));
  return accepted;
}

}  // namespace fclass
