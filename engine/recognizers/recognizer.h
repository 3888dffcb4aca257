// The run-time interface of a generic functional part's recognizer (paper 3.2, fig. 2).
//
// A recognizer receives the primitive parts of one segmented scan, its parameters from
// the class file, the design patterns it may use (in priority order, with priors) and
// the cues known so far, and returns graded hypotheses: which primitive parts realize
// the functional part, under which design pattern, with what grade. It knows nothing of
// the search that calls it, and no class.
//
// Frame: the object frame of SegmentedScan (origin on the support plane, +z up,
// metres). All measurements are SI (m, m², m³, rad).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "engine/core/registry.h"
#include "engine/model/component_spec.h"
#include "engine/model/design_pattern.h"
#include "engine/model/parameter.h"
#include "engine/parts/segmented_scan.h"
#include "engine/parts/space_oracle.h"

namespace fclass {

/// One piece of knowledge in the repository (paper 3.4): published by a hypothesis for
/// one functional part, read by the recognizers of others. Which fields are meaningful
/// depends on `id` (see cue_ids.h and each recognizer's doc).
struct Cue {
  std::string id;          ///< a cue id of cue_ids.h
  std::string from;        ///< the functional part that published it (informational)
  std::vector<int> parts;  ///< primitive part ids the cue is about, sorted
  /// Object frame, m: e.g. a surface's centre or the mean of a support's contact points.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Unit, object frame: e.g. a surface's upward normal, the common normal of wings.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double value = 0;  ///< SI: e.g. the height of a support's top above the ground (m)
  /// Object frame, m: e.g. a support's contact points at the top.
  std::vector<Eigen::Vector3d> points;
};

/// The cues one recognizer call sees (the knowledge repository's view for that call).
class CueSet {
 public:
  void add(Cue cue) { cues_.push_back(std::move(cue)); }
  /// The first cue with this id, or nullptr.
  const Cue* find(const std::string& id) const;
  bool has(const std::string& id) const { return find(id) != nullptr; }
  const std::vector<Cue>& all() const { return cues_; }
  bool empty() const { return cues_.empty(); }

 private:
  std::vector<Cue> cues_;
};

/// One proposed realization of a functional part.
///
/// grade = relative_prior^kPatternPriorExponent × conformance, where relative_prior is
/// the pattern's prior divided by the largest prior among the patterns the call may use
/// (the most popular pattern gets 1), and conformance is the geometric mean of the
/// grades of every measured property against its distribution (and of every graded
/// test, such as the fraction of a free-space volume that could be seen). A hypothesis
/// that fails a hard test, or one of whose properties grades below kMinPropertyGrade,
/// is rejected: grade 0 and `rejection` says why (shown by `fclass hypotheses
/// --verbose`).
struct Hypothesis {
  std::vector<int> primitives;  ///< primitive part ids, sorted ascending
  std::string pattern;          ///< design pattern name
  std::string realization;      ///< the recognizer's realization id of that pattern
  int pattern_rank = 0;         ///< index of the pattern in the call's priority order
  double prior = 0;             ///< relative prior in (0, 1]
  double conformance = 0;       ///< geometric mean of the property grades, [0, 1]
  double grade = 0;             ///< [0, 1]; 0 when rejected
  /// Measured properties, SI units, by name (the parameter's name where one grades it).
  std::map<std::string, double> measurements;
  /// The grade of each graded property, by name.
  std::map<std::string, double> grades;
  std::vector<Cue> cues_out;  ///< cues this hypothesis publishes
  std::string rejection;      ///< empty when accepted

  bool accepted() const { return rejection.empty(); }
};

/// The exponent of the relative pattern prior in the grade: 0.5 keeps the priority
/// order of patterns (four legs before three) without letting a less popular but
/// perfectly conforming pattern fall below the acceptance threshold by its prior alone.
inline constexpr double kPatternPriorExponent = 0.5;
/// A measured property whose grade is below this fails its constraint (a trapezoid or
/// uniform outside its support, a gaussian beyond ~3 sigma).
inline constexpr double kMinPropertyGrade = 0.01;
/// Most accepted hypotheses one call returns (the best ones); bounds the search.
inline constexpr size_t kMaxAcceptedHypotheses = 64;
/// Most rejected hypotheses one call returns (for --verbose), in generation order.
inline constexpr size_t kMaxRejectedHypotheses = 200;

/// Everything one recognizer call gets.
struct RecognizerCall {
  const SegmentedScan& scan;
  const ParamSet& params;  ///< the part's parameters (every declared one, defaults filled)
  /// The design patterns the part may use, in priority order (file order), each with
  /// its realization id, prior and realization parameters.
  std::vector<const DesignPattern*> patterns;
  const CueSet& cues;
  /// Free-space queries against the scan; nullptr: space not seen by points is unknown.
  const SpaceOracle* space = nullptr;
};

/// A recognizer implementation, registered under its spec's id.
struct RecognizerImpl {
  std::string id;
  /// All hypotheses, accepted ones first (grade descending, then pattern rank, then
  /// primitive ids), then rejected ones; deterministic; at most kMaxAcceptedHypotheses
  /// accepted and kMaxRejectedHypotheses rejected.
  std::vector<Hypothesis> (*propose)(const RecognizerCall& call) = nullptr;
  /// n_h (paper 3.5): a cheap estimate of the number of hypotheses from one linear pass
  /// over the parts, refined by the call's cues (the call's params and patterns are
  /// read, nothing is graded).
  double (*estimateCount)(const RecognizerCall& call) = nullptr;
  /// What estimateCount counts, in words ("sticks reaching the ground"). Without cues
  /// the count is 0 only when propose() can accept nothing: the class index
  /// (class_index.h) skips a class on it and says so in these words.
  const char* counted = "";
};

/// W_r (paper 3.5): the expected work per hypothesis under the given cues: the spec's
/// `cost`, doubled for each cue the recognizer reads (cues_read) that is not known —
/// the search that cue would restrict has to be done unrestricted.
double expectedWork(const ComponentSpec& spec, const CueSet& cues);

/// Every built-in recognizer implementation, by id (the same ids as the catalog's
/// recognizer specs).
const Registry<RecognizerImpl>& recognizerImpls();

/// The patterns of `set` named in `names` (all of the set when `names` is empty), in
/// the set's file order; unknown names are skipped (the loader reports them).
std::vector<const DesignPattern*> selectPatterns(const DesignPatternSet& set,
                                                 const std::vector<std::string>& names);

/// Sorts as RecognizerImpl::propose promises and applies the caps.
std::vector<Hypothesis> finishHypotheses(std::vector<Hypothesis> all);

}  // namespace fclass
