// Switches and limits of the verification search (DESIGN.md "The search").
#pragma once

#include <cstddef>
#include <string>

namespace fclass {

/// How Algorithm 2 orders the unexplored functional parts.
enum class PartOrdering {
  kProbabilistic,  ///< decreasing utility U = 1 / W_futile (paper eq. 1–2)
  kArbitrary,      ///< class-file order (the paper's "mechanism turned off")
};

/// "probabilistic" or "arbitrary".
const char* partOrderingName(PartOrdering o);

struct SearchOptions {
  PartOrdering ordering = PartOrdering::kProbabilistic;
  /// Run the whole-object tests at each leaf (paper 3.4); off for experiments.
  bool whole_object_tests = true;
  /// Algorithm 2's threshold on P+: hypotheses whose posterior falls below it are not
  /// explored. Kept low: P+ orders the search, the grade decides the verdict.
  double min_posterior = 0.005;
  /// Most nodes of one class's verification tree; past it the verdict is `undecided`.
  std::size_t max_expansions = 20000;
  /// Most steps kept in a class result's trace (the search goes on past it).
  std::size_t max_trace_steps = 2000;
  /// Verify the classes together (paper 5.4): the class whose next node has the highest
  /// P+ gets the next expansion, and a class stops as soon as an accepted one explains
  /// the object in a way it cannot outdo (classify). Off: one class after another.
  bool interleave = false;
  /// Skip the classes the class index (class_index.h) finds impossible; their verdict
  /// is `rejected` with the index's reason.
  bool class_index = false;

  /// False with a one-line reason naming the field, its value and the bound.
  bool IsValid(std::string* why) const;
};

}  // namespace fclass
