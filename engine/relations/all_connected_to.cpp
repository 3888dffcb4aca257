#include "engine/relations/all_connected_to.h"

#include <algorithm>

#include "engine/relations/connected.h"

namespace fclass {

ComponentSpec allConnectedToSpec() {
  ComponentSpec s;
  s.id = "all_connected_to";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "every other found part is connected to the hub part";
  s.params = {
      ParamSpec::quantity("max_gap", Dimension::kLength, 0.03,
                          "largest distance between a part and the hub"),
      ParamSpec::boolean("accept_occluded", true, "an occluded adjacency counts as connected"),
  };
  s.roles = {{"hub", "the part all others attach to", false}};
  s.implemented = true;
  return s;
}

namespace {
/// connectedSets(hub, other) for every non-empty entry of `others`; fails at the first
/// that is not connected (naming its parts); grade: the smallest grade; value: the
/// number of parts checked.
RelationResult evaluateAllConnectedTo(const RelationCall& c) {
  const std::vector<int>& hub = c.roles.at(0);
  double grade = 1.0;
  int checked = 0;
  for (const std::vector<int>& other : c.others) {
    if (other.empty()) continue;
    const RelationResult r = connectedSets(c.scan, hub, other, c.params.number("max_gap"),
                                           c.params.boolean("accept_occluded"));
    std::string ids;
    for (int id : other) ids += (ids.empty() ? "" : ",") + std::to_string(id);
    if (!r.holds)
      return fails(checked, "parts [" + ids + "] are not connected to the hub: " + r.reason);
    grade = std::min(grade, r.grade);
    ++checked;
  }
  return holds(grade, checked, std::to_string(checked) + " parts connected to the hub");
}
}  // namespace

RelationImpl allConnectedToImpl() { return {"all_connected_to", evaluateAllConnectedTo}; }

}  // namespace fclass
