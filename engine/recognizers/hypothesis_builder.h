// Builds one Hypothesis: records measured properties, grades them against their
// distributions, applies hard tests, and combines everything into the grade described
// in recognizer.h. The first failed test is the rejection reason; later calls are
// ignored so that a rejected hypothesis costs nothing more.
#pragma once

#include <string>
#include <vector>

#include "engine/model/design_pattern.h"
#include "engine/model/distribution.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

class HypothesisBuilder {
 public:
  /// `primitives` (any order; sorted on finish), the pattern, its rank in the call's
  /// patterns and its relative prior (prior / largest prior of the call's patterns).
  HypothesisBuilder(std::vector<int> primitives, const DesignPattern& pattern, int rank,
                    double relative_prior);

  /// Records `value` (SI) under `name` and grades it by `d`. Fails the hypothesis with
  /// "<name> = <value> <unit> outside <distribution>" when the grade is below
  /// kMinPropertyGrade. Returns whether the hypothesis still stands.
  bool measure(const std::string& name, double value, const Distribution& d);
  /// Records a measured value that is not graded (SI).
  void record(const std::string& name, double value);
  /// A graded test that is not a distribution (e.g. the fraction of a volume seen free);
  /// `grade` in [0, 1] enters the geometric mean; below kMinPropertyGrade it fails with
  /// `why`.
  bool factor(const std::string& name, double grade, const std::string& why);
  /// A hard test: fails the hypothesis with `why` when `ok` is false.
  bool require(bool ok, const std::string& why);

  bool ok() const { return h_.rejection.empty(); }
  void addCue(Cue cue) { h_.cues_out.push_back(std::move(cue)); }
  Hypothesis& hypothesis() { return h_; }

  /// The finished hypothesis (grade computed, primitives sorted).
  Hypothesis finish();

 private:
  Hypothesis h_;
  double log_sum_ = 0;
  int graded_ = 0;
};

/// The relative priors of `patterns`: prior / largest prior (1 for all when every prior
/// is 0).
std::vector<double> relativePriors(const std::vector<const DesignPattern*>& patterns);

/// "0.45 m", "12.0 deg", "0.031 m2", "350 ml"-style text of an SI value for messages.
std::string formatSi(double value, Dimension d);

/// "trapezoid[0.25, 0.35, 0.62, 0.85] m"-style text of a distribution (file units).
std::string describe(const Distribution& d);

}  // namespace fclass
