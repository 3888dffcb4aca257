// The common knowledge repository of one class's verification (paper 3.4, alg. 1 l. 9).
//
// It routes the cues published by the hypotheses of the current partial mapping to the
// functional parts whose recognizers read them (as the class file's `cues:` say), and
// memoizes recognizer results by exactly the cues they depended on, so a part explored
// again under the same knowledge costs nothing: this is what keeps the search near
// linear in clutter.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/model/class_model.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

class KnowledgeRepository {
 public:
  explicit KnowledgeRepository(const ClassModel& model);

  /// The cues part `part` (index in model.parts) sees when `assigned[i]` realizes part
  /// i (nullptr: unexplored or left out).
  CueSet cuesFor(size_t part, const std::vector<const Hypothesis*>& assigned) const;

  /// Identity of those cues: equal keys mean the recognizer would see the same cues.
  std::string cueKey(size_t part, const std::vector<const Hypothesis*>& assigned) const;

  /// Memoized propose() results for a part under a cue key; nullptr when not known yet.
  const std::vector<Hypothesis>* recall(size_t part, const std::string& key) const;
  const std::vector<Hypothesis>& remember(size_t part, const std::string& key,
                                          std::vector<Hypothesis> hypotheses);

 private:
  struct Route {
    size_t from;       ///< publishing part
    std::string give;  ///< cue id
  };
  const ClassModel& model_;
  std::vector<std::vector<Route>> routes_;  ///< per receiving part
  std::map<std::pair<size_t, std::string>, std::vector<Hypothesis>> memo_;
};

}  // namespace fclass
