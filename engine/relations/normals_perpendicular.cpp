#include "engine/relations/normals_perpendicular.h"

#include <cmath>
#include <cstdio>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec normalsPerpendicularSpec() {
  ComponentSpec s;
  s.id = "normals_perpendicular";
  s.kind = ComponentKind::kRelation;
  s.doc = "the surface normals of two plate parts are at right angles";
  s.params = {ParamSpec::number("relative_tolerance", 0.01, 0.0, 1.0,
                                "largest deviation from pi/2 as a fraction of pi/2 (the paper "
                                "uses 1%)")};
  s.roles = {{"a", "first plate part", false}, {"b", "second plate part", false}};
  s.implemented = true;
  return s;
}

namespace {
/// Normals: a single plate's normal, or the smallest principal axis of a set of parts.
/// Holds when (π/2 − angle)/(π/2) ≤ relative_tolerance; value: the angle (rad).
RelationResult evaluateNormalsPerpendicular(const RelationCall& c) {
  const double angle = undirectedAngle(describeParts(c.scan, c.roles.at(0)).normal,
                                       describeParts(c.scan, c.roles.at(1)).normal);
  const double rel = (M_PI / 2 - angle) / (M_PI / 2), tol = c.params.number("relative_tolerance");
  char buf[120];
  std::snprintf(buf, sizeof buf, "normals at %.1f deg (%.1f%% off 90 deg, at most %.1f%%)",
                angle * 180 / M_PI, 100 * rel, 100 * tol);
  return rel <= tol ? holds(toleranceGrade(rel, tol), angle, buf) : fails(angle, buf);
}
}  // namespace

RelationImpl normalsPerpendicularImpl() {
  return {"normals_perpendicular", evaluateNormalsPerpendicular};
}

}  // namespace fclass
