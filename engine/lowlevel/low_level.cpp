#include "engine/lowlevel/low_level.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iterator>
#include <string>

#include "engine/core/error.h"
#include "engine/lowlevel/cluster_refinement.h"
#include "engine/lowlevel/crease_edges.h"
#include "engine/lowlevel/jump_edges.h"
#include "engine/lowlevel/neighbourhood.h"
#include "engine/lowlevel/normals.h"
#include "engine/lowlevel/object_frame.h"
#include "engine/lowlevel/object_isolation.h"
#include "engine/lowlevel/region_graph.h"
#include "engine/lowlevel/region_growing.h"
#include "engine/lowlevel/support_plane.h"

namespace fclass {
namespace {

/// CPU time of the calling thread (ms): the stages are single-threaded, and unlike
/// wall time it does not depend on what else the machine runs.
double threadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double msSince(double* t) {
  const double now = threadCpuMs();
  const double ms = now - *t;
  *t = now;
  return ms;
}

}  // namespace

LowLevelResult runLowLevel(const Scan& scan, const LowLevelOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("low-level options: " + why);
  const SourceLocation where{scan.source, 0, 0};
  if (scan.validCount() < static_cast<std::size_t>(options.min_cluster_points))
    throw InputError(where, "only " + std::to_string(scan.validCount()) +
                                " valid points: too few to find an object");

  LowLevelResult res;
  const double start = threadCpuMs();
  double t = start;
  const std::vector<float> ranges = pointRanges(scan);
  const Neighbourhood neighbours =
      scan.organized() ? Neighbourhood::grid(scan)
                       : Neighbourhood::knn(scan, std::max(options.normal_k, options.unorganized_k),
                                            options.unorganized_k);
  res.timing.neighbourhood_ms = msSince(&t);

  // Normals: first for the plane finder's subsample, later for the clusters.
  NormalEstimator normal_estimator(scan, ranges, neighbours, options);
  NormalField field;
  normal_estimator.computeSparse(planeSample(scan, options), &field);
  res.timing.normals_ms = msSince(&t);

  res.ground = findSupportPlane(scan, ranges, &field.normals, options);
  res.up = res.ground.normal;
  res.timing.support_plane_ms = msSince(&t);

  Isolation iso = isolateObjects(scan, ranges, res.ground, neighbours, options);
  double removed_above_band = options.min_height_above_plane;
  if (iso.clusters.empty() && res.ground.found && options.min_height_above_plane > 0) {
    // A flat object lying on the support (a wire, a sheet): try the plane band alone.
    LowLevelOptions lower = options;
    lower.min_height_above_plane = 0;
    iso = isolateObjects(scan, ranges, res.ground, neighbours, lower);
    removed_above_band = 0;
  }
  if (res.ground.found) {  // isolateObjects kept h > planeBand(range) + removed_above_band
    res.ground.removed_base = options.plane_threshold_base + removed_above_band;
    res.ground.removed_factor = options.plane_threshold_factor;
  }
  if (iso.clusters.empty())
    throw InputError(where, "no object above the support plane (no cluster of at least " +
                                std::to_string(options.min_cluster_points) + " points)");
  if (!iso.recovered.empty()) {  // enclosed patches are object, not ground
    std::vector<int> kept;
    std::set_difference(res.ground.inliers.begin(), res.ground.inliers.end(), iso.recovered.begin(),
                        iso.recovered.end(), std::back_inserter(kept));
    res.ground.inliers = std::move(kept);
    res.ground.inlier_count = static_cast<int>(res.ground.inliers.size());
  }
  res.clusters = std::move(iso.clusters);
  res.cluster_of = std::move(iso.cluster_of);
  res.object_indices = res.clusters.front().point_indices;
  res.frame = makeObjectFrame(res.ground, res.clusters.front().centroid);
  std::vector<char> mask(scan.points.size(), 0);
  std::vector<int> todo;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    mask[i] = res.cluster_of[i] >= 0;
    if (mask[i] && !std::isfinite(field.normals[i].x())) todo.push_back(static_cast<int>(i));
  }
  res.timing.isolation_ms = msSince(&t);
  normal_estimator.compute(todo, &field);
  res.timing.normals_ms += msSince(&t);

  res.edge_flags.assign(scan.points.size(), 0);
  markJumpEdges(ranges, mask, neighbours, options, &res.edge_flags);
  markCreaseEdges(field.curvature, mask, options, &res.edge_flags);
  res.timing.edges_ms = msSince(&t);

  const Eigen::Vector3f up = res.up.cast<float>();
  res.regions = growRegions(scan, ranges, field, res.edge_flags, res.cluster_of, neighbours,
                            options, res.ground.found ? &up : nullptr, &res.region_of);
  res.timing.regions_ms = msSince(&t);

  res.graph = buildRegionGraph(scan, ranges, res.region_of, neighbours, options);
  res.timing.graph_ms = msSince(&t);

  res.refinement = refineClusters(scan, ranges, options, &res);
  if (res.refinement.splits > 0 || res.refinement.bridges > 0)
    res.frame = makeObjectFrame(res.ground, res.clusters.front().centroid);
  res.timing.isolation_ms += msSince(&t);

  res.normals = std::move(field.normals);
  res.curvature = std::move(field.curvature);
  res.timing.total_ms = threadCpuMs() - start;
  return res;
}

}  // namespace fclass
