#include "engine/relations/above.h"

#include <cstdio>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec aboveSpec() {
  ComponentSpec s;
  s.id = "above";
  s.kind = ComponentKind::kRelation;
  s.doc = "the upper part's centre is higher than the lower part's";
  s.params = {ParamSpec::quantity("min_height_difference", Dimension::kLength, 0.0,
                                  "smallest height difference of the centres")};
  s.roles = {{"upper", "the higher part", false}, {"lower", "the lower part", false}};
  s.implemented = true;
  return s;
}

namespace {
/// Holds when centroid(upper).z − centroid(lower).z ≥ min_height_difference; value: the
/// difference (m); grade 1.
RelationResult evaluateAbove(const RelationCall& c) {
  const double dz = describeParts(c.scan, c.roles.at(0)).centroid.z() -
                    describeParts(c.scan, c.roles.at(1)).centroid.z();
  const double need = c.params.number("min_height_difference");
  char buf[120];
  std::snprintf(buf, sizeof buf, "centre height difference %.3f m (at least %.3f m)", dz, need);
  return dz >= need && dz > 0 ? holds(1.0, dz, buf) : fails(dz, buf);
}
}  // namespace

RelationImpl aboveImpl() { return {"above", evaluateAbove}; }

}  // namespace fclass
