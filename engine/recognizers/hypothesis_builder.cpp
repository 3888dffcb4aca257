#include "engine/recognizers/hypothesis_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fclass {

HypothesisBuilder::HypothesisBuilder(std::vector<int> primitives, const DesignPattern& pattern,
                                     int rank, double relative_prior) {
  h_.primitives = std::move(primitives);
  h_.pattern = pattern.name;
  h_.realization = pattern.realization;
  h_.pattern_rank = rank;
  h_.prior = relative_prior;
}

bool HypothesisBuilder::measure(const std::string& name, double value, const Distribution& d) {
  if (!ok()) return false;
  h_.measurements[name] = value;
  const double g = d.grade(value);
  h_.grades[name] = g;
  if (!(g >= kMinPropertyGrade))
    return require(false, name + " = " + formatSi(value, d.dimension) + " outside " + describe(d));
  log_sum_ += std::log(g);
  ++graded_;
  return true;
}

void HypothesisBuilder::record(const std::string& name, double value) {
  h_.measurements[name] = value;
}

bool HypothesisBuilder::factor(const std::string& name, double grade, const std::string& why) {
  if (!ok()) return false;
  grade = std::clamp(grade, 0.0, 1.0);
  h_.grades[name] = grade;
  if (!(grade >= kMinPropertyGrade)) return require(false, why);
  log_sum_ += std::log(grade);
  ++graded_;
  return true;
}

bool HypothesisBuilder::require(bool ok_, const std::string& why) {
  if (!ok()) return false;
  if (!ok_) h_.rejection = why.empty() ? "rejected" : why;
  return ok_;
}

Hypothesis HypothesisBuilder::finish() {
  std::sort(h_.primitives.begin(), h_.primitives.end());
  h_.primitives.erase(std::unique(h_.primitives.begin(), h_.primitives.end()), h_.primitives.end());
  if (!ok()) {
    h_.conformance = 0;
    h_.grade = 0;
    h_.cues_out.clear();
    return h_;
  }
  h_.conformance = graded_ ? std::exp(log_sum_ / graded_) : 1.0;
  h_.grade = std::pow(h_.prior, kPatternPriorExponent) * h_.conformance;
  for (Cue& c : h_.cues_out)
    if (c.parts.empty()) c.parts = h_.primitives;
  return h_;
}

std::vector<double> relativePriors(const std::vector<const DesignPattern*>& patterns) {
  double top = 0;
  for (const DesignPattern* p : patterns) top = std::max(top, p->prior);
  std::vector<double> out;
  for (const DesignPattern* p : patterns) out.push_back(top > 0 ? p->prior / top : 1.0);
  return out;
}

std::string formatSi(double value, Dimension d) {
  char buf[64];
  switch (d) {
    case Dimension::kLength:
      std::snprintf(buf, sizeof buf, "%.3f m", value);
      break;
    case Dimension::kArea:
      std::snprintf(buf, sizeof buf, "%.4f m2", value);
      break;
    case Dimension::kVolume:
      std::snprintf(buf, sizeof buf, "%.0f ml", value * 1e6);
      break;
    case Dimension::kAngle:
      std::snprintf(buf, sizeof buf, "%.1f deg", value * 180.0 / M_PI);
      break;
    case Dimension::kNone:
      std::snprintf(buf, sizeof buf, "%.3g", value);
      break;
  }
  return buf;
}

std::string describe(const Distribution& d) {
  const std::optional<Unit> u = findUnit(d.unit);
  const double scale = u && u->to_canonical != 0 ? u->to_canonical : 1.0;
  std::string out = d.kind + "[";
  for (size_t i = 0; i < d.params.size(); ++i) {
    char buf[32];
    // a gaussian's sigma scales like its mean (units are linear: no offsets).
    std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", d.params[i] / scale);
    out += buf;
  }
  out += "]";
  if (d.unit != "1") out += " " + d.unit;
  return out;
}

}  // namespace fclass
