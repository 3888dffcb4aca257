#include "engine/relations/explains_object.h"

#include <cstdio>
#include <set>

namespace fclass {

ComponentSpec explainsObjectSpec() {
  ComponentSpec s;
  s.id = "explains_object";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "the found parts hold most of the object's points (nothing large is left over)";
  s.params = {
      ParamSpec::number("min_fraction", 0.6, 0.0, 1.0,
                        "smallest fraction of the object's part points (cluster 0) that the "
                        "primitive parts of the found functional parts hold"),
  };
  s.roles = {
      {"part", "a functional part of the object (every other found part counts too)", false}};
  s.implemented = true;
  return s;
}

namespace {
/// Points of the primitive parts bound to the role and to every other found functional
/// part, over the points of all primitive parts of the object (cluster 0). Value: that
/// fraction; grade 1 when it holds.
RelationResult evaluateExplainsObject(const RelationCall& c) {
  std::set<int> used(c.roles.at(0).begin(), c.roles.at(0).end());
  for (const std::vector<int>& other : c.others) used.insert(other.begin(), other.end());
  size_t object_points = 0, explained = 0;
  for (const PrimitivePart& p : c.scan.parts) {
    const bool in_object =
        p.id < static_cast<int>(c.scan.part_cluster.size()) && c.scan.part_cluster[p.id] == 0;
    if (!in_object) continue;
    object_points += p.point_indices.size();
    if (used.count(p.id)) explained += p.point_indices.size();
  }
  const double fraction = object_points ? double(explained) / double(object_points) : 0.0;
  const double need = c.params.number("min_fraction");
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "the found parts hold %.0f%% of the object's part points (at least %.0f%%)",
                100 * fraction, 100 * need);
  return fraction >= need ? holds(1.0, fraction, buf) : fails(fraction, buf);
}
}  // namespace

RelationImpl explainsObjectImpl() { return {"explains_object", evaluateExplainsObject}; }

}  // namespace fclass
