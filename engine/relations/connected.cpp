#include "engine/relations/connected.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec connectedSpec() {
  ComponentSpec s;
  s.id = "connected";
  s.kind = ComponentKind::kRelation;
  s.doc = "the parts touch (connected adjacency, or occluded treated as touching unseen)";
  s.params = {
      ParamSpec::quantity("max_gap", Dimension::kLength, 0.02,
                          "largest distance between the parts' closest points"),
      ParamSpec::boolean("accept_occluded", true,
                         "an occluded adjacency is taken as the hypothesis that the parts touch"),
  };
  s.roles = {{"a", "first part", false}, {"b", "second part", false}};
  s.implemented = true;
  return s;
}

RelationResult connectedSets(const SegmentedScan& scan, const std::vector<int>& a,
                             const std::vector<int>& b, double max_gap, bool accept_occluded) {
  if (a.empty() || b.empty()) return fails(0, "a part set is empty");
  double best_gap = std::numeric_limits<double>::infinity();
  bool occluded = false;
  char buf[160];
  for (int i : a)
    for (int j : b)
      if (i == j) return holds(1.0, 0.0, "they share part " + std::to_string(i));
  for (int i : a)
    for (int j : b) {
      const PartRelation* r = scan.relation(i, j);
      if (r && r->connection == Connection::kConnected) {
        std::snprintf(buf, sizeof buf, "parts %d and %d are connected", i, j);
        return holds(1.0, r->min_distance, buf);
      }
      if (r && r->connection == Connection::kOccluded) occluded = true;
      // a recorded adjacency across a real gap is not touching, whatever the distance
      if (r && r->connection == Connection::kDisconnected && r->boundary_length > 0) continue;
      best_gap = std::min(best_gap, partGap(scan, i, j));
    }
  if (best_gap <= max_gap) {
    std::snprintf(buf, sizeof buf, "closest points %.3f m apart (at most %.3f m)", best_gap,
                  max_gap);
    return holds(1.0 - 0.5 * best_gap / std::max(max_gap, 1e-9), best_gap, buf);
  }
  if (occluded && accept_occluded)
    return holds(0.8, best_gap, "occluded adjacency: assumed touching where unseen");
  if (occluded) return fails(best_gap, "only an occluded adjacency, and occlusion is not accepted");
  std::snprintf(buf, sizeof buf, "closest points %.3f m apart (at most %.3f m)", best_gap, max_gap);
  return fails(best_gap, buf);
}

namespace {
/// connectedSets on the two roles; failing that, a role whose hypothesis published
/// contacts (legs extended unseen up to the seat, hidden legs) touches the other role
/// when one of its contacts lies within max_gap of it: the hypothesis that they touch
/// was already tested against the scan by the recognizer. Grade then 0.8.
RelationResult evaluateConnected(const RelationCall& c) {
  const double max_gap = c.params.number("max_gap");
  RelationResult r = connectedSets(c.scan, c.roles.at(0), c.roles.at(1), max_gap,
                                   c.params.boolean("accept_occluded"));
  if (r.holds || c.role_contacts.size() < 2) return r;
  for (int k = 0; k < 2; ++k) {
    const std::vector<int>& other = c.roles.at(1 - k);
    if (other.empty()) continue;
    for (const Eigen::Vector3d& p : c.role_contacts[k]) {
      const double d = distanceToParts(c.scan, p, other);
      if (d <= max_gap) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "a contact its hypothesis gives is %.3f m from the other part (at most "
                      "%.3f m)",
                      d, max_gap);
        return holds(0.8, d, buf);
      }
    }
  }
  return r;
}
}  // namespace

RelationImpl connectedImpl() { return {"connected", evaluateConnected}; }

}  // namespace fclass
