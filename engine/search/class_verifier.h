// Verification of one class against one segmented scan: Algorithm 1 (functional
// verification) driven by Algorithm 2 (utility and probability), paper section 3.4–3.5.
#pragma once

#include <memory>

#include "engine/model/component_spec.h"
#include "engine/model/model_library.h"
#include "engine/parts/segmented_scan.h"
#include "engine/parts/space_oracle.h"
#include "engine/search/class_result.h"
#include "engine/search/search_options.h"

namespace fclass {

/// Searches for a mapping of primitive parts to the functional parts of `model`.
///
/// At each node of the verification tree, Algorithm 2 estimates for every unexplored
/// part that is ready (its generating cue givers explored, knowledge_repository.h) its
/// number of realizations n_h (a recognizer's linear pass, refined by the cues it would
/// see) and its work W_r, and orders the parts by utility
/// U = 1 / ((1 − P+/2)·W_r·n_h). The best part's hypotheses (memoized in the knowledge
/// repository by the cues they used) are each combined with the mapping so far:
/// eq. 4–5 multiply L± by the hypothesis's P(V_h|R+) = its grade and P(V_h|R−) = the
/// part's p_given_not_class, and by (p_given_class, p_given_not_class) of every
/// relation the hypothesis completes. A hypothesis is dropped when it reuses a
/// primitive part already mapped, when a completed relation does not hold, or when no
/// completion could lift its P+ (eq. 3) to SearchOptions::min_posterior; the rest are
/// explored in decreasing P+, and an optional part may also be left out (tried last).
/// Only the best part is expanded at a node: every complete mapping must realize it, so
/// trying another part first could only reach the same leaves again.
///
/// The verdict does not depend on the ordering: a part's hypotheses are always proposed
/// under the same cues, every test of a mapping (disjoint parts, relations, the P+
/// bound, the checking cues, the whole-object tests) depends on the mapping and not on
/// the path to it, so both orderings explore the same set of complete mappings and
/// differ only in how soon they reach an accepted one.
///
/// A leaf (every part explored) first re-checks the hypotheses that checking cue routes
/// reach, then is graded by the geometric mean of its hypotheses' grades and its
/// relations' grades, then the whole-object tests run (each must hold; its grade joins
/// the mean). The search stops at the first leaf whose grade exceeds the class's
/// threshold (accepted). Past SearchOptions::max_expansions nodes it stops with
/// `undecided`.
ClassResult verifyClass(const ClassModel& model, const ModelLibrary& library,
                        const Catalog& catalog, const SegmentedScan& scan, const SpaceOracle* space,
                        const SearchOptions& options);

class Verifier;

/// The search of verifyClass, advanced one expansion at a time (for interleaving
/// classes, paper 5.4): `while (!v.finished()) v.step(); v.result()` is verifyClass.
/// The arguments must outlive the object.
class ClassVerification {
 public:
  ClassVerification(const ClassModel& model, const ModelLibrary& library, const Catalog& catalog,
                    const SegmentedScan& scan, const SpaceOracle* space,
                    const SearchOptions& options);
  ~ClassVerification();
  ClassVerification(ClassVerification&&) noexcept;
  ClassVerification& operator=(ClassVerification&&) noexcept;

  /// True when the search has ended (accepted, exhausted or out of budget).
  bool finished() const;
  /// P+ (eq. 3) of the mapping the next step extends: the root's is the class prior.
  /// Only while !finished().
  double nextPosterior() const;
  /// Expands one node of the verification tree. Only while !finished().
  void step();
  /// The result; only once finished(), and once (it is moved out).
  ClassResult result();
  /// Instead of result(), for a search ended before it finished: verdict `undecided`,
  /// reason `why`, the work done so far in its stats.
  ClassResult stopped(const std::string& why);
  /// Nodes expanded so far.
  size_t expansions() const;

 private:
  std::unique_ptr<Verifier> verifier_;
};

}  // namespace fclass
