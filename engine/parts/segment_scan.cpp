#include "engine/parts/segment_scan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/core/error.h"
#include "engine/lowlevel/low_level.h"
#include "engine/lowlevel/low_level_result.h"
#include "engine/parts/pixel_footprint.h"

namespace fclass {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

Connection toConnection(RegionConnection c) {
  switch (c) {
    case RegionConnection::kConnected:
      return Connection::kConnected;
    case RegionConnection::kOccluded:
      return Connection::kOccluded;
    case RegionConnection::kDisconnected:
      break;
  }
  return Connection::kDisconnected;
}

/// Lower bound of the distance between two parts: distance of their bounding boxes.
double boxGap(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& a,
              const std::vector<int>& b) {
  auto box = [&](const std::vector<int>& idx, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
    lo = Eigen::Vector3d::Constant(INFINITY);
    hi = -lo;
    for (int i : idx) {
      lo = lo.cwiseMin(pts[i]);
      hi = hi.cwiseMax(pts[i]);
    }
  };
  Eigen::Vector3d la, ha, lb, hb;
  box(a, la, ha);
  box(b, lb, hb);
  const Eigen::Vector3d gap = (la - hb).cwiseMax(lb - ha).cwiseMax(0.0);
  return gap.norm();
}

}  // namespace

std::optional<Eigen::Vector3d> parseUpVector(const std::string& text) {
  if (text == "ground") return std::nullopt;
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  std::string rest;
  if (!(in >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || (in >> rest) ||
      !v.allFinite() || v.norm() < 1e-12)
    throw InputError("--up: '" + text + "' is not 'ground' or a non-zero vector X,Y,Z");
  return v;
}

bool SegmentOptions::IsValid(std::string* why) const {
  if (!lowlevel.IsValid(why)) return false;
  if (!merge.IsValid(why)) return false;
  if (!fit.depth_noise.IsValid(why)) return false;
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(fit.stick_elongation > 1))
    return fail("fit.stick_elongation = " + std::to_string(fit.stick_elongation) + " must be > 1");
  if (!(fit.plate_deformation > 0))
    return fail("fit.plate_deformation = " + std::to_string(fit.plate_deformation) +
                " must be > 0");
  if (!(fit.stick_deformation > 0))
    return fail("fit.stick_deformation = " + std::to_string(fit.stick_deformation) +
                " must be > 0");
  if (!(fit.trim_fraction >= 0 && fit.trim_fraction < 0.25))
    return fail("fit.trim_fraction = " + std::to_string(fit.trim_fraction) +
                " must be in [0, 0.25)");
  if (!(relations.cross_cluster_distance >= 0))
    return fail("relations.cross_cluster_distance = " +
                std::to_string(relations.cross_cluster_distance) + " must be >= 0");
  if (!(blobs.min_dimension_ratio > 0 && blobs.min_dimension_ratio <= 1))
    return fail("blobs.min_dimension_ratio = " + std::to_string(blobs.min_dimension_ratio) +
                " must be in (0, 1]");
  if (!(oracle.tolerance_abs >= 0 && oracle.tolerance_rel >= 0))
    return fail("oracle tolerances must be >= 0");
  return true;
}

SegmentOptions SegmentOptions::forStride(int stride) const {
  if (stride <= 1) return *this;
  auto scaled = [stride](int count) {
    return std::max(1, static_cast<int>(std::lround(static_cast<double>(count) / stride)));
  };
  SegmentOptions out = *this;
  out.lowlevel.min_cluster_points = scaled(lowlevel.min_cluster_points);
  out.lowlevel.min_region_points = scaled(lowlevel.min_region_points);
  out.merge.min_part_points = scaled(merge.min_part_points);
  return out;
}

SegmentedScan segmentScan(const Scan& scan, const SegmentOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const SegmentOptions o = options.forStride(scan.stride);
  const auto t_start = Clock::now();
  SegmentedScan s;
  s.source = scan.source;
  s.grid_width = scan.width;
  s.grid_height = scan.height;
  s.stride = scan.stride;

  const LowLevelResult ll = runLowLevel(scan, o.lowlevel);
  s.timing.ground = ll.timing.support_plane_ms;
  s.timing.lowlevel = ll.timing.total_ms;
  const auto t_parts = Clock::now();

  const Eigen::Isometry3d T = ll.frame.sensor_to_object;
  s.sensor_to_object = T;
  s.sensor_origin = T * scan.sensor_origin.cast<double>();
  s.depth_noise = o.fit.depth_noise;
  s.ground.found = ll.ground.found;
  s.ground.normal_sensor = ll.ground.normal;
  s.ground.offset_sensor = ll.ground.offset;
  s.ground.rms = ll.ground.rms;
  s.ground.inliers = ll.ground.inlier_count;
  s.ground.scan_indices = ll.ground.inliers;
  s.ground.removed_base = ll.ground.removed_base;
  s.ground.removed_factor = ll.ground.removed_factor;
  s.cluster_count = static_cast<int>(ll.clusters.size());
  s.clusters_parted = ll.refinement.splits;
  s.clusters_joined = ll.refinement.bridges;

  // Points of every cluster, in the object frame.
  std::vector<int> local_of(scan.points.size(), -1);
  for (size_t c = 0; c < ll.clusters.size(); ++c)
    for (int i : ll.clusters[c].point_indices) {
      if (i < 0 || static_cast<size_t>(i) >= scan.points.size() || local_of[i] >= 0) continue;
      local_of[i] = static_cast<int>(s.points.size());
      s.points.push_back(T * scan.points[i].cast<double>());
      s.scan_index.push_back(i);
      s.point_cluster.push_back(static_cast<int>(c));
    }
  const size_t np = s.points.size();
  std::vector<Eigen::Vector3d> normals(np, Eigen::Vector3d::Constant(NAN));
  const bool have_normals = ll.normals.size() == scan.points.size();
  for (size_t k = 0; k < np && have_normals; ++k) {
    const Eigen::Vector3f& n = ll.normals[s.scan_index[k]];
    if (n.allFinite()) normals[k] = T.linear() * n.cast<double>();
  }
  // Pixel footprints (m²) on pinhole grids, the holes inside surfaces included.
  std::vector<double> point_area;
  const SpaceOracle oracle(scan, T, o.oracle);
  if (oracle.mode() == SpaceOracleMode::kPinhole && have_normals)
    point_area = pixelFootprints(scan, ll.normals, oracle.intrinsics(), s.scan_index, local_of,
                                 o.lowlevel.jump_threshold_base, o.lowlevel.jump_threshold_factor);

  // Regions and region graph in local indices.
  const int nr = static_cast<int>(ll.regions.size());
  std::vector<std::vector<int>> regions(nr);
  std::vector<int> region_cluster(nr, -1);
  s.point_region.assign(np, -1);
  for (int r = 0; r < nr; ++r) {
    region_cluster[r] = ll.regions[r].cluster;
    for (int i : ll.regions[r].point_indices) {
      if (i < 0 || static_cast<size_t>(i) >= local_of.size() || local_of[i] < 0) continue;
      regions[r].push_back(local_of[i]);
      s.point_region[local_of[i]] = r;
    }
  }
  std::vector<RegionLink> links;
  for (const RegionAdjacency& a : ll.graph) {
    if (a.a < 0 || a.b < 0 || a.a >= nr || a.b >= nr) continue;
    links.push_back({std::min(a.a, a.b), std::max(a.a, a.b), toConnection(a.connection),
                     a.boundary_length, a.occluder});
  }
  // Only the object's regions (and clutter's when wanted) become parts.
  std::vector<std::vector<int>> kept(nr);
  for (int r = 0; r < nr; ++r)
    if (o.clutter_parts || region_cluster[r] == 0) kept[r] = regions[r];
  MergeOptions merge = o.merge;
  merge.boundary_points_per_pixel = 2.0 * std::max(1, o.lowlevel.graph_window);
  std::vector<std::vector<int>> groups = mergeRegions(s.points, normals, kept, links, merge);
  groups.erase(std::remove_if(groups.begin(), groups.end(),
                              [&](const std::vector<int>& g) {
                                size_t n = 0;
                                for (int r : g) n += kept[r].size();
                                return n == 0;
                              }),
               groups.end());

  // Fit the parts; a flat part shaped like a cross becomes its spine and its lobes
  // (cross_splitting.h), each region then belonging to the piece holding most of it.
  s.point_part.assign(np, -1);
  std::vector<int> part_of_region(nr, -1);
  std::map<std::pair<int, int>, std::pair<int, int>> link_stats;  // (a,b) -> (flags, length)
  for (size_t g = 0; g < groups.size(); ++g) {
    std::vector<int> idx;
    for (int r : groups[g]) idx.insert(idx.end(), kept[r].begin(), kept[r].end());
    std::sort(idx.begin(), idx.end());
    const int cluster = region_cluster[groups[g][0]];
    PrimitivePart whole = fitPart(s.points, idx, s.sensor_origin, o.fit, normals, point_area);
    const CrossSplit split = splitCross(s.points, idx, whole, o.cross);
    if (split.pieces.empty()) {
      whole.id = static_cast<int>(s.parts.size());
      for (int i : idx) s.point_part[i] = whole.id;
      for (int r : groups[g]) part_of_region[r] = whole.id;
      s.part_cluster.push_back(cluster);
      s.parts.push_back(std::move(whole));
      continue;
    }
    const int first = static_cast<int>(s.parts.size());
    for (const std::vector<int>& piece : split.pieces) {
      PrimitivePart p = fitPart(s.points, piece, s.sensor_origin, o.fit, normals, point_area);
      p.id = static_cast<int>(s.parts.size());
      for (int i : piece) s.point_part[i] = p.id;
      s.part_cluster.push_back(cluster);
      s.parts.push_back(std::move(p));
    }
    for (const PieceBoundary& pb : split.boundaries)
      link_stats[{first + pb.a, first + pb.b}] = {1, pb.length};
    for (int r : groups[g]) {
      std::map<int, int> votes;
      for (int i : kept[r]) ++votes[s.point_part[i]];
      int best = first, most = -1;
      for (const auto& kv : votes)
        if (kv.second > most) best = kv.first, most = kv.second;
      part_of_region[r] = best;
    }
  }

  // Relations: part-level connection from the region graph.
  const int n_parts = static_cast<int>(s.parts.size());
  for (const RegionLink& l : links) {
    const int ga = part_of_region[l.a], gb = part_of_region[l.b];
    if (ga < 0 || gb < 0 || ga == gb) continue;
    auto& st = link_stats[{std::min(ga, gb), std::max(ga, gb)}];
    st.first |= l.connection == Connection::kConnected  ? 1
                : l.connection == Connection::kOccluded ? 2
                                                        : 4;
    st.second += l.boundary_length;
  }
  for (int a = 0; a < n_parts; ++a)
    for (int b = a + 1; b < n_parts; ++b) {
      auto it = link_stats.find({a, b});
      Connection c = Connection::kDisconnected;
      int len = 0;
      if (it != link_stats.end()) {
        c = (it->second.first & 1)   ? Connection::kConnected
            : (it->second.first & 2) ? Connection::kOccluded
                                     : Connection::kDisconnected;
        len = it->second.second;
      }
      const bool same_cluster = s.part_cluster[a] == s.part_cluster[b];
      if (!same_cluster && it == link_stats.end() &&
          boxGap(s.points, s.parts[a].point_indices, s.parts[b].point_indices) >
              o.relations.cross_cluster_distance)
        continue;
      PartRelation r =
          relateParts(s.parts[a], s.parts[b], s.points, c, len, o.relations.max_points);
      if (!same_cluster && it == link_stats.end() &&
          r.min_distance > o.relations.cross_cluster_distance)
        continue;
      s.relations.push_back(r);
    }
  s.timing.parts = msSince(t_parts);

  const auto t_mid = Clock::now();
  s.blobs = findBlobs(s.parts, s.relations, s.points, o.blobs);
  s.containers = findContainers(s.parts, s.relations, s.points, &oracle, o.containers);
  s.timing.midlevel = msSince(t_mid);
  s.timing.total = msSince(t_start);
  return s;
}

}  // namespace fclass
