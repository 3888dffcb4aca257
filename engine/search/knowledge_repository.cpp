#include "engine/search/knowledge_repository.h"

namespace fclass {

KnowledgeRepository::KnowledgeRepository(const ClassModel& model)
    : model_(model), routes_(model.parts.size()) {
  auto indexOf = [&](const std::string& name) {
    for (size_t i = 0; i < model.parts.size(); ++i)
      if (model.parts[i].name == name) return i;
    return model.parts.size();
  };
  for (const CueModel& cue : model.cues) {
    const size_t from = indexOf(cue.from);
    if (from == model.parts.size()) continue;
    for (const std::string& to : cue.to) {
      const size_t t = indexOf(to);
      if (t < model.parts.size()) routes_[t].push_back({from, cue.give});
    }
  }
}

CueSet KnowledgeRepository::cuesFor(size_t part,
                                    const std::vector<const Hypothesis*>& assigned) const {
  CueSet out;
  for (const Route& r : routes_[part]) {
    const Hypothesis* h = assigned[r.from];
    if (!h) continue;
    for (const Cue& c : h->cues_out)
      if (c.id == r.give) {
        Cue routed = c;
        routed.from = model_.parts[r.from].name;
        out.add(std::move(routed));
      }
  }
  return out;
}

std::string KnowledgeRepository::cueKey(size_t part,
                                        const std::vector<const Hypothesis*>& assigned) const {
  std::string key;
  for (const Route& r : routes_[part]) {
    const Hypothesis* h = assigned[r.from];
    if (!h) continue;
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
