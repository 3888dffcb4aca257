// What verifying one class against one scan found (the search's result; reporting is
// the caller's).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "engine/recognizers/recognizer.h"

namespace fclass {

enum class Verdict {
  kAccepted,   ///< a mapping of every required part passed relations and whole-object tests
  kRejected,   ///< the search ended without such a mapping
  kUndecided,  ///< the expansion budget ran out first
};

/// "accepted", "rejected" or "undecided".
const char* verdictName(Verdict v);

/// What one recognizer's propose() calls returned and cost, beside what Algorithm 2
/// estimated for the same calls (paper 3.5: n_h and W_r), so a wrong estimate shows.
struct RecognizerWork {
  std::size_t calls = 0;
  double estimated_hypotheses = 0;  ///< sum of n_h (estimateCount) under each call's cues
  std::size_t hypotheses = 0;       ///< sum of hypotheses returned, accepted or not
  std::size_t accepted = 0;         ///< sum of accepted hypotheses returned
  double estimated_work = 0;        ///< sum of W_r (expectedWork) under each call's cues
  double seconds = 0;  ///< measured propose() time, steady clock (varies from run to run)

  RecognizerWork& operator+=(const RecognizerWork& o);
};

/// Work done by a search, counted so that orderings compare by work, not by clocks.
struct SearchStats {
  std::size_t expansions = 0;        ///< nodes of the verification tree visited
  std::size_t recognizer_calls = 0;  ///< propose() calls actually run
  std::size_t memo_hits = 0;         ///< propose() results served by the repository
  std::size_t hypotheses = 0;        ///< hypotheses returned by those calls
  std::size_t relation_checks = 0;   ///< relation evaluations
  std::size_t whole_object_tests = 0;
  std::map<std::string, RecognizerWork> recognizers;  ///< by recognizer id

  SearchStats& operator+=(const SearchStats& o);
};

/// The functional part of the class and what realizes it in the accepted mapping.
struct PartAssignment {
  std::string part;       ///< functional part name
  bool found = false;     ///< false: an optional part left out
  Hypothesis hypothesis;  ///< meaningful when found
};

/// One step of the verification tree, for --trace.
struct TraceStep {
  int depth = 0;        ///< 0 = the root's children
  std::string part;     ///< functional part tried
  std::string pattern;  ///< "(absent)" for an optional part left out
  std::vector<int> primitives;
  double hypothesis_grade = 0;
  double posterior = 0;  ///< P+ after adding the hypothesis
  double utility = 0;    ///< U of the part when it was chosen
  std::string outcome;   ///< "explored", "accepted leaf", "pruned: …", "failed: …"
};

struct ClassResult {
  std::string class_name;
  std::string variant;  ///< the class file's variant ("" for the main description)
  Verdict verdict = Verdict::kRejected;
  double grade = 0;                         ///< the best leaf grade found, [0, 1]
  double posterior = 0;                     ///< P+ of the accepted (or best) mapping
  double threshold = 0;                     ///< the class's grade threshold
  std::vector<PartAssignment> parts;        ///< class-file order; filled when accepted
  std::vector<std::string> explored_order;  ///< functional parts in the order the path chose them
  std::string reason;                       ///< why rejected or undecided; empty when accepted
  SearchStats stats;
  std::vector<TraceStep> trace;
  bool trace_truncated = false;

  /// "class_name" or "class_name/variant", as ClassModel::id().
  std::string id() const { return variant.empty() ? class_name : class_name + "/" + variant; }
};

}  // namespace fclass
