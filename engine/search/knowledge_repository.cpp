#include "engine/search/knowledge_repository.h"

#include <algorithm>

namespace fclass {

namespace {

/// True when `to` is reachable from `from` along `edges` (per node: its successors).
bool reaches(const std::vector<std::vector<size_t>>& edges, size_t from, size_t to) {
  std::vector<char> seen(edges.size(), 0);
  std::vector<size_t> stack{from};
  while (!stack.empty()) {
    const size_t n = stack.back();
    stack.pop_back();
    if (n == to) return true;
    if (seen[n]) continue;
    seen[n] = 1;
    for (size_t m : edges[n]) stack.push_back(m);
  }
  return false;
}

}  // namespace

KnowledgeRepository::KnowledgeRepository(const ClassModel& model)
    : model_(model), routes_(model.parts.size()), givers_(model.parts.size()) {
  auto indexOf = [&](const std::string& name) {
    for (size_t i = 0; i < model.parts.size(); ++i)
      if (model.parts[i].name == name) return i;
    return model.parts.size();
  };
  std::vector<std::vector<size_t>> successors(model.parts.size());
  for (const CueModel& cue : model.cues) {
    const size_t from = indexOf(cue.from);
    if (from == model.parts.size()) continue;
    for (const std::string& to : cue.to) {
      const size_t t = indexOf(to);
      if (t >= model.parts.size()) continue;
      const bool generating = t != from && !reaches(successors, t, from);
      routes_[t].push_back({from, cue.give, generating});
      if (!generating) continue;
      successors[from].push_back(t);
      if (std::find(givers_[t].begin(), givers_[t].end(), from) == givers_[t].end())
        givers_[t].push_back(from);
    }
  }
}

bool KnowledgeRepository::isChecked(size_t part) const {
  for (const Route& r : routes_[part])
    if (!r.generating) return true;
  return false;
}

CueSet KnowledgeRepository::cuesFor(size_t part, const std::vector<const Hypothesis*>& assigned,
                                    CueRoutes routes) const {
  CueSet out;
  for (const Route& r : routes_[part]) {
    const Hypothesis* h = assigned[r.from];
    if (!h || !follows(r, routes)) continue;
    for (const Cue& c : h->cues_out)
      if (c.id == r.give) {
        Cue routed = c;
        routed.from = model_.parts[r.from].name;
        out.add(std::move(routed));
      }
  }
  return out;
}

std::string KnowledgeRepository::cueKey(size_t part, const std::vector<const Hypothesis*>& assigned,
                                        CueRoutes routes) const {
  std::string key;
  for (const Route& r : routes_[part]) {
    const Hypothesis* h = assigned[r.from];
    if (!h || !follows(r, routes)) continue;
    key += std::to_string(r.from) + ":" + r.give + ":" + h->pattern + ":";
    for (int p : h->primitives) key += std::to_string(p) + ",";
    key += ";";
  }
  return key;
}

const std::vector<Hypothesis>* KnowledgeRepository::recall(size_t part,
                                                           const std::string& key) const {
  auto it = memo_.find({part, key});
  return it == memo_.end() ? nullptr : &it->second;
}

const std::vector<Hypothesis>& KnowledgeRepository::remember(size_t part, const std::string& key,
                                                             std::vector<Hypothesis> hypotheses) {
  return memo_[{part, key}] = std::move(hypotheses);
}

}  // namespace fclass
