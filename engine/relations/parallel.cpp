#include "engine/relations/parallel.h"

#include <cmath>
#include <cstdio>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec parallelSpec() {
  ComponentSpec s;
  s.id = "parallel";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts' directions are parallel (within a tolerance)";
  s.params = {ParamSpec::quantity("tolerance", Dimension::kAngle, 0.2618,
                                  "largest angle between the directions")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  s.implemented = true;
  return s;
}

namespace {
/// Holds when the angle between the directions is ≤ tolerance; grade
/// toleranceGrade(angle, tolerance); value: the angle (rad).
RelationResult evaluateParallel(const RelationCall& c) {
  const double angle = undirectedAngle(describeParts(c.scan, c.roles.at(0)).direction,
                                       describeParts(c.scan, c.roles.at(1)).direction);
  const double tol = c.params.number("tolerance");
  char buf[120];
  std::snprintf(buf, sizeof buf, "directions at %.1f deg (at most %.1f deg)", angle * 180 / M_PI,
                tol * 180 / M_PI);
  return angle <= tol ? holds(toleranceGrade(angle, tol), angle, buf) : fails(angle, buf);
}
}  // namespace

RelationImpl parallelImpl() { return {"parallel", evaluateParallel}; }

}  // namespace fclass
