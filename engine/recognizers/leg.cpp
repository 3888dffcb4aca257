// leg (paper 4.3.1: "a stick or a collection of several sticks joined together").
//
// Realizations:
//  - single_stick: every leg shape (leg.h) whose lower end is within ground_gap of the
//    support plane, counted above the band removed with the plane (groundGapAt).
//  - joined_sticks: chains of 2..max_members leg shapes, the first reaching the ground,
//    each next one starting (lower end) within max_joint_gap of the previous one's
//    upper end.
// Measured and graded: length (summed along the chain), thickness (the thinnest member),
// tilt (the chain's bottom-to-top vector against up).
// Cue read: supported_surface (the upper end must be within max_top_gap of those parts,
// which the leg may not use). Cues written: none.
#include "engine/recognizers/leg.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "engine/core/disjoint_sets.h"
#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec legSpec() {
  ComponentSpec s;
  s.id = "leg";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a stick or joined sticks from the ground up to the part it holds";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("length", Dimension::kLength, "length along the (bent) stick axis",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("thickness", Dimension::kLength, "stick diameter",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::distribution("tilt", Dimension::kAngle, "angle between the stick and up",
                              Distribution::gaussian(0.0, 0.35, Dimension::kAngle)),
      ParamSpec::quantity("ground_gap", Dimension::kLength, 0.03,
                          "largest height of the lower end above the support plane, counted "
                          "from the band removed with the plane"),
      ParamSpec::quantity("max_top_gap", Dimension::kLength, 0.05,
                          "largest gap between the upper end and the supported surface given "
                          "as a cue"),
  };
  s.realizations = {
      {"single_stick", "one stick", {}},
      {"joined_sticks",
       "several sticks connected end to end",
       {ParamSpec::integer("max_members", 3, 2, 8, "most sticks in one leg"),
        ParamSpec::quantity("max_joint_gap", Dimension::kLength, 0.02,
                            "largest gap between joined stick ends")}},
  };
  s.cues_read = {cues::kSupportedSurface};
  s.implemented = true;
  return s;
}

std::optional<LegShape> legShape(const PrimitivePart& p) {
  LegShape l;
  l.part = p.id;
  if (p.kind == PartKind::kStick) {
    l.bottom = lowerEnd(p);
    l.top = upperEnd(p);
    l.length = p.length;
    l.thickness = p.thickness;
  } else if (p.quadric.type == QuadricType::kCylinder || p.quadric.type == QuadricType::kCone) {
    const Eigen::Vector3d a =
        p.quadric.axis.z() >= 0 ? p.quadric.axis : Eigen::Vector3d(-p.quadric.axis);
    if (a.z() < 1e-6) return std::nullopt;
    // the axis line through the fit's centre, cut at the part's height range
    const Eigen::Vector3d c = p.quadric.center;
    l.bottom = c + a * ((p.min_z - c.z()) / a.z());
    l.top = c + a * ((p.max_z - c.z()) / a.z());
    l.length = (l.top - l.bottom).norm();
    l.thickness = 2 * p.quadric.radius;
  } else {
    return std::nullopt;
  }
  l.tilt = tiltFromUp(l.top - l.bottom);
  return l;
}

namespace {

/// Connected groups of 2D points on a grid of `cell` (m): points in the same or
/// 8-neighbouring occupied cells are together. Groups in order of their first point.
std::vector<std::vector<int>> groupsOnGrid(const std::vector<Eigen::Vector2d>& xy, double cell) {
  std::map<std::pair<long, long>, int> cell_of;  // cell -> its set
  std::vector<int> set_of(xy.size());
  const auto key = [&](const Eigen::Vector2d& p) {
    return std::make_pair(static_cast<long>(std::floor(p.x() / cell)),
                          static_cast<long>(std::floor(p.y() / cell)));
  };
  for (size_t i = 0; i < xy.size(); ++i) {
    const int next = static_cast<int>(cell_of.size());
    set_of[i] = cell_of.try_emplace(key(xy[i]), next).first->second;
  }
  DisjointSets sets(cell_of.size());
  for (const auto& [k, n] : cell_of)
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cell_of.find({k.first + dx, k.second + dy});
        if (it != cell_of.end()) sets.unite(it->second, n);
      }
  std::map<int, int> group_of_root;
  std::vector<std::vector<int>> groups;
  for (size_t i = 0; i < xy.size(); ++i) {
    const int next = static_cast<int>(groups.size());
    const auto [it, fresh] = group_of_root.try_emplace(sets.find(set_of[i]), next);
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(static_cast<int>(i));
  }
  return groups;
}

}  // namespace

namespace {

/// The median, over slices `slice` (m) long along a straight stick's axis, of its width
/// across (axes.col(1)): a leg flaring into the seat at its top, or a foot's blur, widens
/// a few slices and the overall width (extents(1)) with them, not the median. Infinity
/// when fewer than three slices hold five points.
double medianSliceWidth(const SegmentedScan& scan, const PrimitivePart& p, double slice) {
  std::map<long, std::pair<double, double>> across;  // slice -> (min, max)
  std::map<long, int> count;
  const Eigen::Vector3d along = p.axes.col(0), side = p.axes.col(1);
  for (int i : p.point_indices) {
    const Eigen::Vector3d d = scan.points[i] - p.centroid;
    const long k = static_cast<long>(std::floor(d.dot(along) / slice));
    const double w = d.dot(side);
    auto [it, fresh] = across.try_emplace(k, w, w);
    if (!fresh) it->second = {std::min(it->second.first, w), std::max(it->second.second, w)};
    ++count[k];
  }
  std::vector<double> widths;
  for (const auto& [k, range] : across)
    if (count[k] >= 5) widths.push_back(range.second - range.first);
  if (widths.size() < 3) return INFINITY;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  return widths[widths.size() / 2];
}

}  // namespace

std::vector<LegShape> legShapes(const SegmentedScan& scan, const PrimitivePart& p) {
  std::vector<LegShape> out;
  const double span = p.max_z - p.min_z;
  // Feet are apart by a seat's width; a foot's points spread by its width and by the
  // depth noise across the ray (two sigma each way): they are grouped on a grid that fine.
  const double cell = std::max(0.03, 2 * scan.noiseAt(p.centroid));
  // A leg rises at least three grid cells (more than its foot's blur).
  if (p.kind == PartKind::kStick && p.deformed && span >= 3 * cell) {
    std::vector<Eigen::Vector2d> low;
    std::vector<double> low_z;
    for (int i : p.point_indices)
      if (scan.points[i].z() <= p.min_z + 0.5 * span) {
        low.push_back(scan.points[i].head<2>());
        low_z.push_back(scan.points[i].z());
      }
    const std::vector<std::vector<int>> feet = groupsOnGrid(low, cell);
    for (const std::vector<int>& foot : feet) {
      if (foot.size() < std::max<size_t>(5, low.size() / 20)) continue;  // a speck, not a foot
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      double bottom = INFINITY, radius = 0, spread = 0;
      for (int k : foot) c += low[k], bottom = std::min(bottom, low_z[k]);
      c /= static_cast<double>(foot.size());
      for (int k : foot) {
        radius = std::max(radius, (low[k] - c).norm());
        spread += (low[k] - c).squaredNorm();
      }
      double top = bottom;
      for (int i : p.point_indices)
        if ((scan.points[i].head<2>() - c).norm() <= radius + cell)
          top = std::max(top, scan.points[i].z());
      if (top - bottom < 0.5 * span) continue;  // a stub, not a leg up to the rail
      LegShape l;
      l.part = p.id;
      l.bottom = Eigen::Vector3d(c.x(), c.y(), bottom);
      l.top = Eigen::Vector3d(c.x(), c.y(), top);
      l.length = top - bottom;
      // The foot's width: twice the rms distance of its points from their centre (the
      // whole part's area / length would count the rail too).
      l.thickness = 2 * std::sqrt(spread / static_cast<double>(foot.size()));
      l.tilt = 0;
      out.push_back(l);
    }
  }
  if (!out.empty()) return out;
  if (std::optional<LegShape> l = legShape(p)) {
    if (p.kind == PartKind::kStick && !p.deformed)
      l->thickness = std::min(l->thickness, medianSliceWidth(scan, p, cell));
    out.push_back(*l);
  }
  return out;
}

namespace {

/// Grades one chain of legs (bottom first).
Hypothesis gradeLeg(const RecognizerCall& call, const std::vector<LegShape>& chain,
                    const DesignPattern& pat, int rank, double prior) {
  std::vector<int> ids;
  double length = 0, thickness = 1e9;
  for (const LegShape& l : chain) {
    ids.push_back(l.part);
    length += l.length;
    thickness = std::min(thickness, l.thickness);
  }
  HypothesisBuilder b(ids, pat, rank, prior);
  const ParamSet& P = call.params;
  const Eigen::Vector3d bottom = chain.front().bottom, top = chain.back().top;
  b.record("bottom_height", bottom.z());
  b.require(bottom.z() <= groundGapAt(call, bottom),
            "the lower end is " + formatSi(bottom.z(), Dimension::kLength) + " above the ground (" +
                groundGapText(call, bottom) + ")");
  if (const Cue* surface = call.cues.find(cues::kSupportedSurface)) {
    b.require(!sharesPart(ids, surface->parts), "uses a part of the supported surface");
    const double d = b.ok() ? distanceToParts(call.scan, top, surface->parts) : 0;
    b.record("top_gap", d);
    b.require(d <= P.number("max_top_gap"),
              "the upper end is " + formatSi(d, Dimension::kLength) +
                  " from the supported surface (at most max_top_gap " +
                  formatSi(P.number("max_top_gap"), Dimension::kLength) + ")");
  }
  b.measure("length", length, P.distribution("length"));
  b.measure("thickness", thickness, P.distribution("thickness"));
  b.measure("tilt", tiltFromUp(top - bottom), P.distribution("tilt"));
  return b.finish();
}

std::vector<Hypothesis> proposeLeg(const RecognizerCall& call) {
  std::vector<LegShape> legs;
  for (const PrimitivePart& p : call.scan.parts)
    for (const LegShape& l : legShapes(call.scan, p)) legs.push_back(l);
  std::vector<Hypothesis> out;
  forPatterns(call, "single_stick", [&](const DesignPattern& pat, int rank, double prior) {
    for (const LegShape& l : legs) out.push_back(gradeLeg(call, {l}, pat, rank, prior));
  });
  forPatterns(call, "joined_sticks", [&](const DesignPattern& pat, int rank, double prior) {
    const int max_members = int(pat.params.number("max_members"));
    const double joint = pat.params.number("max_joint_gap");
    std::vector<LegShape> chain;
    std::function<void()> extend = [&] {
      if (chain.size() >= 2) out.push_back(gradeLeg(call, chain, pat, rank, prior));
      if (int(chain.size()) >= max_members || out.size() > 4 * kMaxRejectedHypotheses) return;
      for (const LegShape& next : legs) {
        bool used = false;
        for (const LegShape& c : chain) used |= c.part == next.part;
        if (used || (next.bottom - chain.back().top).norm() > joint) continue;
        if (next.top.z() <= chain.back().top.z()) continue;  // chains go upward
        chain.push_back(next);
        extend();
        chain.pop_back();
      }
    };
    for (const LegShape& first : legs) {
      if (first.bottom.z() > groundGapAt(call, first.bottom)) continue;
      chain = {first};
      extend();
    }
  });
  return finishHypotheses(std::move(out));
}

/// Leg shapes whose lower end is within ground_gap (single_stick), twice that when
/// joined_sticks is allowed; with a supported_surface cue only those whose top is within
/// max_top_gap of the cue's height.
double estimateLeg(const RecognizerCall& call) {
  const Cue* surface = call.cues.find(cues::kSupportedSurface);
  double n = 0;
  for (const PrimitivePart& p : call.scan.parts) {
    if (p.kind != PartKind::kStick || p.min_z > groundGapAt(call, p)) continue;
    if (surface && std::abs(p.max_z - surface->value) > call.params.number("max_top_gap") + 0.05)
      continue;
    n += 1;
  }
  return usesRealization(call, "joined_sticks") ? 2 * n : n;
}

}  // namespace

RecognizerImpl legImpl() { return {"leg", proposeLeg, estimateLeg, "sticks reaching the ground"}; }

}  // namespace fclass
