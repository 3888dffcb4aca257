// The common knowledge repository of one class's verification (paper 3.4, alg. 1 l. 9).
//
// It routes the cues published by the hypotheses of the current partial mapping to the
// functional parts whose recognizers read them (as the class file's `cues:` say), and
// memoizes recognizer results by exactly the cues they depended on, so a part explored
// again under the same knowledge costs nothing: this is what keeps the search near
// linear in clutter.
//
// Routes come in two kinds, so that the order of the search never changes what it
// finds. A *generating* route feeds a cue to a recognizer when it proposes hypotheses:
// its receiver is explored only after its giver, whatever the ordering, so a part's
// hypotheses are always proposed under the same cues. The generating routes are the
// class file's cues in declaration order, less any that would close a cycle (a seat
// gives the support its surface; the support's contact points back to the seat would
// make each wait for the other). A route left out that way is a *checking* route: once
// a mapping is complete, the receiver's hypothesis must still be accepted by its
// recognizer under every cue of the mapping.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/model/class_model.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Which routes a query follows.
enum class CueRoutes {
  kGenerating,  ///< the routes that shape a part's proposals (and the search order)
  kAll,         ///< every route, checking ones included (the complete mapping's test)
};

class KnowledgeRepository {
 public:
  explicit KnowledgeRepository(const ClassModel& model);

  /// The cues part `part` (index in model.parts) sees along `routes` when `assigned[i]`
  /// realizes part i (nullptr: unexplored or left out).
  CueSet cuesFor(size_t part, const std::vector<const Hypothesis*>& assigned,
                 CueRoutes routes = CueRoutes::kGenerating) const;

  /// Identity of those cues: equal keys mean the recognizer would see the same cues.
  std::string cueKey(size_t part, const std::vector<const Hypothesis*>& assigned,
                     CueRoutes routes = CueRoutes::kGenerating) const;

  /// The parts that feed `part` along generating routes: they are explored before it.
  const std::vector<size_t>& generatingGivers(size_t part) const { return givers_[part]; }

  /// True when some checking route ends at `part`.
  bool isChecked(size_t part) const;

  /// Memoized propose() results for a part under a cue key; nullptr when not known yet.
  const std::vector<Hypothesis>* recall(size_t part, const std::string& key) const;
  const std::vector<Hypothesis>& remember(size_t part, const std::string& key,
                                          std::vector<Hypothesis> hypotheses);

 private:
  struct Route {
    size_t from;       ///< publishing part
    std::string give;  ///< cue id
    bool generating;   ///< false: a checking route (see the file comment)
  };
  bool follows(const Route& r, CueRoutes routes) const {
    return r.generating || routes == CueRoutes::kAll;
  }
  const ClassModel& model_;
  std::vector<std::vector<Route>> routes_;   ///< per receiving part
  std::vector<std::vector<size_t>> givers_;  ///< per receiving part, generating only
  std::map<std::pair<size_t, std::string>, std::vector<Hypothesis>> memo_;
};

}  // namespace fclass
