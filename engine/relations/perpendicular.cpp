#include "engine/relations/perpendicular.h"

#include <cmath>
#include <cstdio>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec perpendicularSpec() {
  ComponentSpec s;
  s.id = "perpendicular";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts' directions are at right angles (within a tolerance)";
  s.params = {
      ParamSpec::quantity("tolerance", Dimension::kAngle, 0.3491, "largest deviation from 90 deg")};
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  s.implemented = true;
  return s;
}

namespace {
/// Directions: see PartSetShape::direction (surface normal, or stick axis). Holds when
/// |90° − angle| ≤ tolerance; grade toleranceGrade(deviation, tolerance); value: angle.
RelationResult evaluatePerpendicular(const RelationCall& c) {
  const double angle = undirectedAngle(describeParts(c.scan, c.roles.at(0)).direction,
                                       describeParts(c.scan, c.roles.at(1)).direction);
  const double dev = M_PI / 2 - angle, tol = c.params.number("tolerance");
  char buf[120];
  std::snprintf(buf, sizeof buf, "directions at %.1f deg (90 +- %.1f deg)", angle * 180 / M_PI,
                tol * 180 / M_PI);
  return dev <= tol ? holds(toleranceGrade(dev, tol), angle, buf) : fails(angle, buf);
}
}  // namespace

RelationImpl perpendicularImpl() { return {"perpendicular", evaluatePerpendicular}; }

}  // namespace fclass
