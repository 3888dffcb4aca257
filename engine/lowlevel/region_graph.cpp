#include "engine/lowlevel/region_graph.h"

#include <algorithm>
#include <map>
#include <utility>

#include "engine/lowlevel/jump_edges.h"

namespace fclass {

std::vector<RegionAdjacency> buildRegionGraph(const Scan& scan, const std::vector<float>& ranges,
                                              const std::vector<int>& region_of,
                                              const Neighbourhood& neighbours,
                                              const LowLevelOptions& options) {
  struct Acc {
    int links = 0, continuous = 0, jumps = 0, a_nearer = 0, boundary = 0;
    double jump_sum = 0;
  };
  std::map<std::pair<int, int>, Acc> acc;
  const int n = static_cast<int>(scan.points.size());
  std::vector<int> touched;  // regions this point links to (boundary counting)
  for (int i = 0; i < n; ++i) {
    const int ri = region_of[i];
    if (ri < 0) continue;
    touched.clear();
    neighbours.forEach(i, options.graph_window, [&](int j, int steps) {
      const int rj = region_of[j];
      if (rj < 0 || rj == ri) return;
      if (std::find(touched.begin(), touched.end(), rj) == touched.end()) touched.push_back(rj);
      // Each unordered link once on grids (j > i); k-NN links are not symmetric, so
      // there every directed link counts.
      if (neighbours.organized() && j < i) return;
      const int a = std::min(ri, rj), b = std::max(ri, rj);
      Acc& e = acc[{a, b}];
      ++e.links;
      if (!isDepthJump(options, ranges[i], ranges[j], steps)) {
        ++e.continuous;
        return;
      }
      ++e.jumps;
      const float ra = ri == a ? ranges[i] : ranges[j];
      const float rb = ri == a ? ranges[j] : ranges[i];
      if (ra < rb) ++e.a_nearer;
      e.jump_sum += static_cast<double>(rb) - ra;
    });
    for (int rj : touched) ++acc[{std::min(ri, rj), std::max(ri, rj)}].boundary;
  }
  std::vector<RegionAdjacency> graph;
  for (const auto& [key, e] : acc) {
    if (e.links < options.min_boundary_links) continue;
    RegionAdjacency adj;
    adj.a = key.first;
    adj.b = key.second;
    adj.boundary_length = e.boundary;
    adj.continuous_links = e.continuous;
    adj.jump_links = e.jumps;
    adj.a_nearer_links = e.a_nearer;
    adj.mean_jump = e.jumps > 0 ? e.jump_sum / e.jumps : 0.0;
    if (e.continuous >= options.connected_fraction * e.links) {
      adj.connection = RegionConnection::kConnected;
    } else if (e.a_nearer >= options.occlusion_consistency * e.jumps) {
      adj.connection = RegionConnection::kOccluded;
      adj.occluder = adj.a;
    } else if (e.jumps - e.a_nearer >= options.occlusion_consistency * e.jumps) {
      adj.connection = RegionConnection::kOccluded;
      adj.occluder = adj.b;
    } else {
      adj.connection = RegionConnection::kDisconnected;
    }
    graph.push_back(adj);
  }
  return graph;
}

}  // namespace fclass
