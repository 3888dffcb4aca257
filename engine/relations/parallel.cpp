#include "engine/relations/parallel.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec parallelSpec() {
  ComponentSpec s;
  s.id = "parallel";
  s.kind = ComponentKind::kRelation;
  s.doc =
      "the parts' directions are parallel (within a tolerance): sticks' axes, plates' normals, "
      "or a stick's axis and the long axis of a plate twice as long as wide";
  s.params = {ParamSpec::quantity("tolerance", Dimension::kAngle, 0.2618,
                                  "largest angle between the directions")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  s.implemented = true;
  return s;
}

namespace {

/// A plate at least this many times as long as it is wide is a bar (a flat grip, a
/// slat): it runs along its long axis as a stick runs along its own.
constexpr double kBarElongation = 2.0;

/// The line a part set runs along: a stick's axis, a bar's long axis; nullopt for a
/// plate that is not a bar (it has a normal, no line).
std::optional<Eigen::Vector3d> lineOf(const PartSetShape& s) {
  if (s.sticks_only) return s.direction;
  if (s.extents(0) >= kBarElongation * std::max(s.extents(1), 1e-9)) return s.axes.col(0);
  return std::nullopt;
}

/// Holds when the angle between the directions is ≤ tolerance; grade
/// toleranceGrade(angle, tolerance); value: the angle (rad). Two sticks or two plates
/// compare their directions (axes, normals); a stick and a bar compare their lines.
RelationResult evaluateParallel(const RelationCall& c) {
  const PartSetShape a = describeParts(c.scan, c.roles.at(0));
  const PartSetShape b = describeParts(c.scan, c.roles.at(1));
  Eigen::Vector3d da = a.direction, db = b.direction;
  if (a.sticks_only != b.sticks_only) {
    const std::optional<Eigen::Vector3d> la = lineOf(a), lb = lineOf(b);
    if (la && lb) da = *la, db = *lb;
  }
  const double angle = undirectedAngle(da, db);
  const double tol = c.params.number("tolerance");
  char buf[120];
  std::snprintf(buf, sizeof buf, "directions at %.1f deg (at most %.1f deg)", angle * 180 / M_PI,
                tol * 180 / M_PI);
  return angle <= tol ? holds(toleranceGrade(angle, tol), angle, buf) : fails(angle, buf);
}
}  // namespace

RelationImpl parallelImpl() { return {"parallel", evaluateParallel}; }

}  // namespace fclass
