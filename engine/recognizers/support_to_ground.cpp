// support_to_ground (paper 3.3, 4.3.1, fig. 10).
//
// The supported surface: the parts of the supported_surface cue when given; without it,
// every plate that at least one candidate leg (or blob) reaches is tried in turn (the
// recognizer then proposes supports "for any part", as the paper describes the uncued
// search). Candidate legs are leg shapes (leg.h) whose lower end is within ground_gap of
// the ground, whose axis is within max_leg_tilt of up, whose thickness grades above
// zero under leg_thickness, and whose upper end is within max_top_gap of the surface —
// or, when the leg and the surface are in an occluded adjacency (the leg passes behind
// the surface, paper 4.1), whose axis extended up to the surface's underside meets it
// within max_top_gap of its ground projection (the extended top is then the leg's
// connection point).
//
// Realizations:
//  - legs (count N): every N-subset of the surface's candidate legs (at most
//    kMaxLegCandidates legs, the closest tops first; at most kMaxCombinations subsets per
//    surface) whose lower ends are pairwise apart by at least max(2 cm, 2 × the thicker
//    leg's thickness).
//  - leg_with_base: one candidate leg (its lower end may be higher than ground_gap when a
//    base carries it) plus the base: every other part lying below 30% of the surface's
//    height, reaching the ground and within max_top_gap of the leg's lower end.
//  - blob: a mid-level blob reaching the ground whose top comes within max_top_gap of the
//    surface (or that contains it; then its other parts are the support).
// Stability (stability.h) is a hard test for every realization: the connection points
// (leg tops; a blob's top band) must enclose the surface's centre (one leg: within
// max_centre_offset of it), and at least min_support_fraction (blob:
// min_footprint_fraction) of the surface's ground projection must lie inside the
// support's footprint. Graded: height (of the surface centre, or the highest leg top
// without a surface) and leg_thickness (the worst leg).
// Cue read: supported_surface. Cue written: support_top (the legs, their top points,
// value = mean top height).
#include "engine/recognizers/support_to_ground.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/leg.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/connected.h"
#include "engine/relations/part_geometry.h"
#include "engine/relations/stability.h"

namespace fclass {

ComponentSpec supportToGroundSpec() {
  ComponentSpec s;
  s.id = "support_to_ground";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "legs, one leg with a base, or a blob holding a part stably at a height";
  s.cost = 3.0;
  s.params = {
      ParamSpec::distribution("height", Dimension::kLength,
                              "height of the supported surface (or of the support's top) above "
                              "the support plane",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::quantity("ground_gap", Dimension::kLength, 0.03,
                          "largest height of a leg's lower end above the support plane"),
      ParamSpec::quantity("max_top_gap", Dimension::kLength, 0.05,
                          "largest gap between a leg's upper end and the supported surface"),
      ParamSpec::distribution("leg_thickness", Dimension::kLength, "diameter of each leg",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::quantity("max_leg_tilt", Dimension::kAngle, 0.5236,
                          "largest angle between a leg and up"),
      ParamSpec::quantity("min_centre_margin", Dimension::kLength, 0.03,
                          "how far inside the polygon of three or more connection points the "
                          "supported part's centre must lie (first stability test)"),
      ParamSpec::number("min_support_fraction", 0.6, 0.0, 1.0,
                        "smallest fraction of the supported part's ground projection that "
                        "must lie inside the support polygon (second stability test)"),
  };
  s.realizations = {
      {"legs",
       "N separate legs whose contact polygon contains the supported part's centre",
       {ParamSpec::integer("count", 4, 1, 12, "number of legs")}},
      {"leg_with_base",
       "one central leg standing on a base (a star of sticks or a plate)",
       {ParamSpec::quantity("max_centre_offset", Dimension::kLength, 0.05,
                            "largest horizontal distance of the leg from the supported centre")}},
      {"blob",
       "a blob of plates under the supported part (a couch, a pedestal)",
       {ParamSpec::number("min_footprint_fraction", 0.5, 0.0, 1.0,
                          "smallest fraction of the supported part's ground projection covered "
                          "by the blob's footprint")}},
  };
  s.cues_read = {cues::kSupportedSurface};
  s.cues_written = {cues::kSupportTop};
  s.implemented = true;
  return s;
}

namespace {

/// Most candidate legs considered per supported surface (closest tops first).
constexpr size_t kMaxLegCandidates = 12;
/// Most leg subsets graded per supported surface and pattern.
constexpr int kMaxCombinations = 2000;
/// The base of a one-legged support lies below this fraction of the surface's height.
constexpr double kBaseHeightFraction = 0.3;

struct Surface {
  std::vector<int> parts;
  PartSetShape shape;
};

struct Candidate {
  LegShape leg;
  double top_gap = 0;
};

/// Candidate legs ignoring the surface (ground, tilt, thickness); `need_ground` false
/// keeps legs whose lower end is above the ground (carried by a base).
std::vector<LegShape> legCandidates(const RecognizerCall& call, bool need_ground) {
  const ParamSet& P = call.params;
  std::vector<LegShape> out;
  for (const PrimitivePart& p : call.scan.parts) {
    std::optional<LegShape> l = legShape(p);
    if (!l) continue;
    if (need_ground && l->bottom.z() > P.number("ground_gap")) continue;
    if (l->tilt > P.number("max_leg_tilt")) continue;
    if (P.distribution("leg_thickness").grade(l->thickness) < kMinPropertyGrade) continue;
    out.push_back(*l);
  }
  return out;
}

/// The legs reaching `surface`, closest tops first, at most kMaxLegCandidates.
std::vector<Candidate> legsReaching(const RecognizerCall& call, const Surface& surface,
                                    const std::vector<LegShape>& legs) {
  std::vector<Candidate> out;
  const double max_gap = call.params.number("max_top_gap");
  const std::vector<Eigen::Vector2d> under = convexHull(groundProjection(call.scan, surface.parts));
  for (const LegShape& l : legs) {
    if (contains(surface.parts, l.part)) continue;
    const double d = distanceToParts(call.scan, l.top, surface.parts);
    if (d <= max_gap) {
      out.push_back({l, d});
      continue;
    }
    // An occluded adjacency is the hypothesis that the leg goes on, unseen behind the
    // surface, up to it: the leg is extended along its axis to the surface's underside.
    bool occluded = false;
    for (int s : surface.parts)
      occluded |= partConnection(call.scan, l.part, s) == Connection::kOccluded;
    const Eigen::Vector3d axis = l.top - l.bottom;
    if (!occluded || axis.z() <= 1e-6 || l.top.z() > surface.shape.min_z) continue;
    LegShape extended = l;
    extended.top = l.top + axis * ((surface.shape.min_z - l.top.z()) / axis.z());
    if (!insideConvex(under, extended.top.head<2>(), max_gap)) continue;
    out.push_back({extended, distanceToParts(call.scan, extended.top, surface.parts)});
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.top_gap != b.top_gap ? a.top_gap < b.top_gap : a.leg.part < b.leg.part;
  });
  if (out.size() > kMaxLegCandidates) out.resize(kMaxLegCandidates);
  return out;
}

/// The surfaces to support: the cue's, or every plate.
std::vector<Surface> surfaces(const RecognizerCall& call) {
  std::vector<Surface> out;
  if (const Cue* c = call.cues.find(cues::kSupportedSurface)) {
    out.push_back({c->parts, describeParts(call.scan, c->parts)});
    return out;
  }
  for (const PrimitivePart& p : call.scan.parts)
    if (p.kind == PartKind::kPlate) out.push_back({{p.id}, describeParts(call.scan, {p.id})});
  return out;
}

/// Common grading: height, the stability tests, the support_top cue.
void gradeSupport(HypothesisBuilder& b, const RecognizerCall& call, const Surface& surface,
                  const SupportGeometry& g, double centre_offset, double min_fraction) {
  b.measure("height", surface.shape.centroid.z(), call.params.distribution("height"));
  if (!b.ok()) return;
  const StabilityResult st =
      assessStability(g.connections, g.footprint, surface.shape.centroid.head<2>(),
                      groundProjection(call.scan, surface.parts), centre_offset, min_fraction);
  b.record("support_fraction", st.support_fraction);
  b.record("centre_margin", st.centre_margin);
  b.require(st.stable, "unstable: " + st.reason);
  // A centre on the edge of the legs' polygon (a four-legged layout missing one leg
  // puts it on the diagonal) tips over: it must lie inside by a margin.
  const double margin = call.params.number("min_centre_margin");
  if (g.connections.size() >= 3)
    b.require(st.centre_margin >= margin, "unstable: the supported centre lies " +
                                              formatSi(st.centre_margin, Dimension::kLength) +
                                              " inside the connection polygon (at least " +
                                              formatSi(margin, Dimension::kLength) + ")");
  Cue top;
  top.id = cues::kSupportTop;
  top.points = g.tops;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& t : g.tops) mean += t;
  if (!g.tops.empty()) mean /= double(g.tops.size());
  top.point = mean;
  top.value = mean.z();
  b.addCue(top);
}

void proposeLegs(const RecognizerCall& call, const std::vector<Surface>& surfs,
                 std::vector<Hypothesis>& out) {
  const std::vector<LegShape> legs = legCandidates(call, true);
  forPatterns(call, "legs", [&](const DesignPattern& pat, int rank, double prior) {
    const int count = int(pat.params.number("count"));
    for (const Surface& s : surfs) {
      const std::vector<Candidate> cand = legsReaching(call, s, legs);
      if (int(cand.size()) < count) continue;
      std::vector<int> pick(count);
      for (int i = 0; i < count; ++i) pick[i] = i;
      int combos = 0;
      for (;;) {
        if (++combos > kMaxCombinations) break;
        std::vector<int> ids;
        std::vector<LegShape> chosen;
        for (int i : pick) {
          ids.push_back(cand[i].leg.part);
          chosen.push_back(cand[i].leg);
        }
        HypothesisBuilder b(ids, pat, rank, prior);
        // distinct legs: lower ends apart
        double worst_grade = 2, worst_thickness = 0;
        for (size_t i = 0; i < chosen.size() && b.ok(); ++i) {
          const double g = call.params.distribution("leg_thickness").grade(chosen[i].thickness);
          if (g < worst_grade) worst_grade = g, worst_thickness = chosen[i].thickness;
          for (size_t j = i + 1; j < chosen.size(); ++j) {
            const double apart = (chosen[i].bottom - chosen[j].bottom).head<2>().norm();
            const double need =
                std::max(0.02, 2 * std::max(chosen[i].thickness, chosen[j].thickness));
            if (!b.require(apart >= need, "legs " + std::to_string(chosen[i].part) + " and " +
                                              std::to_string(chosen[j].part) +
                                              " stand on the same spot"))
              break;
          }
        }
        if (b.ok()) {
          b.measure("leg_thickness", worst_thickness, call.params.distribution("leg_thickness"));
          SupportGeometry g;
          for (const LegShape& l : chosen) {
            g.tops.push_back(l.top);
            g.connections.push_back(l.top.head<2>());
            g.footprint.push_back(l.top.head<2>());
            g.footprint.push_back(l.bottom.head<2>());
          }
          gradeSupport(b, call, s, g, 0.0, call.params.number("min_support_fraction"));
        }
        b.record("supported_part", s.parts.front());
        out.push_back(b.finish());
        // next combination (lexicographic)
        int i = count - 1;
        while (i >= 0 && pick[i] == int(cand.size()) - count + i) --i;
        if (i < 0) break;
        ++pick[i];
        for (int j = i + 1; j < count; ++j) pick[j] = pick[j - 1] + 1;
      }
    }
  });
}

void proposeLegWithBase(const RecognizerCall& call, const std::vector<Surface>& surfs,
                        std::vector<Hypothesis>& out) {
  const std::vector<LegShape> legs = legCandidates(call, false);
  const ParamSet& P = call.params;
  forPatterns(call, "leg_with_base", [&](const DesignPattern& pat, int rank, double prior) {
    for (const Surface& s : surfs)
      for (const Candidate& c : legsReaching(call, s, legs)) {
        std::vector<int> base;
        for (const PrimitivePart& p : call.scan.parts) {
          if (p.id == c.leg.part || contains(s.parts, p.id)) continue;
          if (p.max_z > kBaseHeightFraction * s.shape.centroid.z()) continue;
          if (p.min_z > P.number("ground_gap")) continue;
          if (distanceToParts(call.scan, c.leg.bottom, {p.id}) > P.number("max_top_gap")) continue;
          base.push_back(p.id);
        }
        std::vector<int> ids = base;
        ids.push_back(c.leg.part);
        HypothesisBuilder b(ids, pat, rank, prior);
        b.record("supported_part", s.parts.front());
        b.record("base_parts", double(base.size()));
        if (b.require(!base.empty() || c.leg.bottom.z() <= P.number("ground_gap"),
                      "the leg does not reach the ground and no base carries it")) {
          b.measure("leg_thickness", c.leg.thickness, P.distribution("leg_thickness"));
          SupportGeometry g = supportGeometry(call.scan, base);
          g.connections = {c.leg.top.head<2>()};
          g.tops = {c.leg.top};
          g.footprint.push_back(c.leg.bottom.head<2>());
          gradeSupport(b, call, s, g, pat.params.number("max_centre_offset"),
                       P.number("min_support_fraction"));
        }
        out.push_back(b.finish());
      }
  });
}

void proposeBlob(const RecognizerCall& call, const std::vector<Surface>& surfs,
                 std::vector<Hypothesis>& out) {
  const ParamSet& P = call.params;
  forPatterns(call, "blob", [&](const DesignPattern& pat, int rank, double prior) {
    for (const Blob& blob : call.scan.blobs)
      for (const Surface& s : surfs) {
        std::vector<int> support;
        for (int id : blob.parts)
          if (!contains(s.parts, id)) support.push_back(id);
        if (support.empty()) continue;
        const RelationResult touch =
            connectedSets(call.scan, support, s.parts, P.number("max_top_gap"), true);
        if (!touch.holds && !sharesPart(blob.parts, s.parts)) continue;
        HypothesisBuilder b(support, pat, rank, prior);
        b.record("supported_part", s.parts.front());
        b.record("blob", blob.id);
        double bottom = 1e9;
        for (int id : support) bottom = std::min(bottom, call.scan.parts[id].min_z);
        if (b.require(bottom <= P.number("ground_gap"), "the blob's lowest point is " +
                                                            formatSi(bottom, Dimension::kLength) +
                                                            " above the ground"))
          gradeSupport(b, call, s, supportGeometry(call.scan, support), 0.0,
                       pat.params.number("min_footprint_fraction"));
        out.push_back(b.finish());
      }
  });
}

std::vector<Hypothesis> proposeSupportToGround(const RecognizerCall& call) {
  const std::vector<Surface> surfs = surfaces(call);
  std::vector<Hypothesis> out;
  proposeLegs(call, surfs, out);
  proposeLegWithBase(call, surfs, out);
  proposeBlob(call, surfs, out);
  return finishHypotheses(std::move(out));
}

/// s = sticks whose lower end is within ground_gap (and, with a supported_surface cue,
/// whose top is within max_top_gap + 5 cm of the surface's height); n_h = Σ over legs
/// patterns of C(min(s, kMaxLegCandidates), N) + s (leg_with_base) + blobs (blob).
double estimateSupportToGround(const RecognizerCall& call) {
  const Cue* surface = call.cues.find(cues::kSupportedSurface);
  int s = 0;
  for (const PrimitivePart& p : call.scan.parts) {
    if (p.kind != PartKind::kStick || p.min_z > call.params.number("ground_gap")) continue;
    if (surface && std::abs(p.max_z - surface->value) > call.params.number("max_top_gap") + 0.05)
      continue;
    ++s;
  }
  const int m = std::min<int>(s, int(kMaxLegCandidates));
  double n = 0;
  for (const DesignPattern* p : call.patterns) {
    if (p->realization == "legs") n += choose(m, int(p->params.number("count")));
    if (p->realization == "leg_with_base") n += s;
    if (p->realization == "blob") n += double(call.scan.blobs.size());
  }
  return n;
}

}  // namespace

RecognizerImpl supportToGroundImpl() {
  return {"support_to_ground", proposeSupportToGround, estimateSupportToGround};
}

}  // namespace fclass
