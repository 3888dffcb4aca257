#include "engine/relations/similar_size.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec similarSizeSpec() {
  ComponentSpec s;
  s.id = "similar_size";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts have similar area and largest extent";
  s.params = {ParamSpec::number("max_ratio", 1.6, 1.0, 100.0,
                                "largest ratio of the larger to the smaller measure")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  s.implemented = true;
  return s;
}

namespace {
double ratio(double x, double y) {
  const double lo = std::min(x, y), hi = std::max(x, y);
  return lo > 0 ? hi / lo : (hi > 0 ? 1e9 : 1.0);
}

/// Measures: the summed area and the largest extent of each set. Holds when both ratios
/// (larger / smaller) are ≤ max_ratio; value: the larger ratio; grade
/// toleranceGrade(ln ratio, ln max_ratio).
RelationResult evaluateSimilarSize(const RelationCall& c) {
  const PartSetShape a = describeParts(c.scan, c.roles.at(0));
  const PartSetShape b = describeParts(c.scan, c.roles.at(1));
  const double r = std::max(ratio(a.area, b.area), ratio(a.extents(0), b.extents(0)));
  const double max_ratio = c.params.number("max_ratio");
  char buf[120];
  std::snprintf(buf, sizeof buf, "size ratio %.2f (at most %.2f)", r, max_ratio);
  if (r > max_ratio) return fails(r, buf);
  return holds(max_ratio > 1 ? toleranceGrade(std::log(r), std::log(max_ratio)) : 1.0, r, buf);
}
}  // namespace

RelationImpl similarSizeImpl() { return {"similar_size", evaluateSimilarSize}; }

}  // namespace fclass
