#include "engine/relations/similar_size.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

/// Radius (m) round a depth jump's contact point within which the two parts' points
/// tell which of them lies behind: a few pixels of a part near a sensor at 1-4 m.
constexpr double kBehindRadius = 0.02;

/// True when a part of `ids` meets a part outside them at a depth jump (an occluded
/// relation) and lies behind it there: its points within kBehindRadius of the gap's
/// closest pair (plus the gap) are farther from the sensor, on average, than the other
/// part's. The view cuts the set off there: its seen area and extent are lower bounds.
bool cutOffByView(const SegmentedScan& scan, const std::vector<int>& ids) {
  auto meanRange = [&](int id, const Eigen::Vector3d& at, double radius) {
    double sum = 0;
    int n = 0;
    for (int i : scan.parts.at(id).point_indices) {
      const Eigen::Vector3d& q = scan.points[i];
      if ((q - at).norm() > radius) continue;
      sum += (q - scan.sensor_origin).norm();
      ++n;
    }
    return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  };
  for (const PartRelation& r : scan.relations) {
    if (r.connection != Connection::kOccluded) continue;
    const bool has_a = std::count(ids.begin(), ids.end(), r.a) > 0;
    const bool has_b = std::count(ids.begin(), ids.end(), r.b) > 0;
    if (has_a == has_b) continue;
    const int inside = has_a ? r.a : r.b, other = has_a ? r.b : r.a;
    const double radius = kBehindRadius + r.min_distance;
    if (meanRange(inside, r.contact, radius) > meanRange(other, r.contact, radius)) return true;
  }
  return false;
}

/// Measures: the summed area and the largest extent of each set. Holds when both ratios
/// (larger / smaller) are ≤ max_ratio; value: the larger ratio; grade
/// toleranceGrade(ln ratio, ln max_ratio). When they are not and the smaller set (by
/// area) is cut off by the view (cutOffByView: a handle behind the roller's end), what
/// is hidden may make up the difference: the sets' widths (extent 1, across their
/// length, which the cut does not shorten) are compared instead.
RelationResult evaluateSimilarSize(const RelationCall& c) {
  const PartSetShape a = describeParts(c.scan, c.roles.at(0));
  const PartSetShape b = describeParts(c.scan, c.roles.at(1));
  double r = std::max(ratio(a.area, b.area), ratio(a.extents(0), b.extents(0)));
  const double max_ratio = c.params.number("max_ratio");
  char buf[160];
  std::snprintf(buf, sizeof buf, "size ratio %.2f (at most %.2f)", r, max_ratio);
  if (r > max_ratio) {
    const std::vector<int>& smaller = a.area < b.area ? c.roles.at(0) : c.roles.at(1);
    if (!cutOffByView(c.scan, smaller)) return fails(r, buf);
    const double seen = r;
    r = ratio(a.extents(1), b.extents(1));
    std::snprintf(buf, sizeof buf,
                  "width ratio %.2f (at most %.2f; the smaller, seen %.2f times smaller, is cut "
                  "off by the view)",
                  r, max_ratio, seen);
    if (r > max_ratio) return fails(r, buf);
  }
  return holds(max_ratio > 1 ? toleranceGrade(std::log(r), std::log(max_ratio)) : 1.0, r, buf);
}
}  // namespace

RelationImpl similarSizeImpl() { return {"similar_size", evaluateSimilarSize}; }

}  // namespace fclass
