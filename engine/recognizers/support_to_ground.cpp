// support_to_ground (paper 3.3, 4.3.1, fig. 10).
//
// The supported surface: the parts of the supported_surface cue when given; without it,
// every plate that at least one candidate leg (or blob) reaches is tried in turn (the
// recognizer then proposes supports "for any part", as the paper describes the uncued
// search). Candidate legs are leg shapes (leg.h) whose lower end is within ground_gap of
// the ground (above what was removed with the plane: groundGapAt), whose axis is within
// max_leg_tilt of up, whose thickness grades above zero under leg_thickness, and whose upper end is
// within max_top_gap of the surface — or, when the leg and the surface are in an occluded adjacency
// (the leg passes behind the surface, paper 4.1), whose axis extended up to the surface's underside
// meets it within max_top_gap of its ground projection (the extended top is then the leg's
// connection point; the gap up to it must not have been seen free, unless it is within two
// sigma of depth noise, which the sensor does not resolve).
//
// Realizations:
//  - legs (count N): every N-subset of the surface's candidate legs (at most
//    kMaxLegCandidates legs, the closest tops first; at most kMaxCombinations subsets per
//    surface) whose lower ends are pairwise apart by at least max(2 cm, 2 × the thicker
//    leg's thickness). With max_hidden H, also (N − h)-subsets for h = 1..H, the h legs
//    the sensor could not see standing where the seen ones predict (hiddenLegPositions),
//    only when the candidates stand on fewer than N distinct spots (else a hidden leg
//    would stand in for a seen one):
//    each such place must lie under the surface, and the column a leg there would fill
//    must not have been seen free by the space oracle (at most max_seen_free_fraction of
//    it, and at most kHiddenFootMaxFree of its foot) — a seat whose missing leg's place
//    is seen empty has no hidden leg. The places follow from the surface's centre, known
//    two ways (its seen points' centroid, their rectangle's centre): the column is tested
//    at both predictions and half-way, the one least seen free for the bounds deciding.
//    Each hidden leg multiplies in hidden_leg_grade.
//  - leg_with_base: one candidate leg (its lower end may be higher than ground_gap when a
//    base carries it) plus the base: every other part lying below 30% of the surface's
//    height, reaching the ground and within max_top_gap of the leg's lower end. A seen
//    base is symmetric about the leg (a star, a disc): its footprint holds the disc of
//    kSymmetricBaseFootprint of its farthest seen point's distance from the leg's foot
//    (one arm seen stands for the star). With no base seen, the leg's lower end within
//    ground_gap (the band removed with the plane included) and that band at least
//    min_hidden_base_height high, the base is unseen, not absent: a disc of
//    hidden_base_radius around the leg's foot, and the grade multiplies in
//    hidden_base_grade. Either disc is published as support_footprint.
//  - blob: a mid-level blob reaching the ground whose top comes within max_top_gap of the
//    surface (or that contains it; then its other parts are the support).
//  - body: the parts of any kind hanging below the surface (lowest point more than
//    max_top_gap under the surface's), joined to it or to its rims (connected parts no
//    higher than it that hang less) through connected parts that hang below it too, or
//    passing behind one of them (occluded) with their centroid under the surface: side
//    panels, a plinth, an upholstered base, panel ends, a pedestal whose top the
//    surface's front edge hides. What rises from the surface's level (a back) is not
//    part of it. Its stability polygon (connections
//    and footprint) is the hull of its points within ground_gap of the ground; where
//    that hull does not hold the surface, also of the hull's corners mirrored through
//    the surface's centre that lie under it and whose column the sensor did not see
//    free (at most max_seen_free_fraction, and at most kHiddenFootMaxFree of its foot, as
//    for a hidden leg; they lower the grade); where even that does
//    not, and the body is closed underneath (at most kMaxOpenColumns of the columns
//    under the surface seen free), also the places under the surface the sensor could
//    not see down to (lowering the grade too). A body none of whose parts reaches the
//    ground but whose lowest point is at most max_hidden_foot_height above the ground gap
//    stands on feet it hides: only on the places under the surface where the sensor did
//    not see the floor below that point (as a closed body, whatever the open share). A
//    level face in it (a plate or a flat strip, not a deformed stick) of half the
//    surface's area or more is what the surface rests on (an object on a seat). A part
//    reaching the ground holds the surface only if it rises to a quarter of its height
//    or, a stick, more than twice its width (a base's foot sloping up to its hub): what
//    lies on the floor carries nothing up. A body that reaches the ground with a plate
//    (a pedestal's base, panel ends) must hold min_panel_footprint_fraction of the
//    surface, not min_footprint_fraction (the footprint is extended to the latter first).
//  - every realization, with max_hanging_drop > 0: an upright plate connected to the
//    surface, and for blob and body also one among their parts, at
//    least half as wide as the surface's shorter side, hanging from the surface more
//    than max_hanging_drop and ending more than hanging_end_height above the ground, is
//    a box's side: the surface is the top of a box standing on something (hangingFace).
//    A face that reaches lower ends where it narrows below that width (a box's side the
//    segmentation joined to the leg or apron under it).
// Stability (stability.h) is a hard test for every realization: the connection points
// (leg tops; a blob's top band) must enclose the surface's centre (one leg: within
// max_centre_offset of it), and at least min_support_fraction (blob:
// min_footprint_fraction) of the surface's ground projection must lie inside the
// support's footprint. Graded: height (of the surface centre, or the highest leg top
// without a surface) and leg_thickness (the worst leg).
// Cue read: supported_surface. Cues written: support_top (the legs, their top points,
// value = mean top height) and, for an unseen base, support_footprint (its disc).
#include "engine/recognizers/support_to_ground.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/leg.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/connected.h"
#include "engine/relations/free_space.h"
#include "engine/relations/part_geometry.h"
#include "engine/relations/stability.h"

namespace fclass {

ComponentSpec supportToGroundSpec() {
  ComponentSpec s;
  s.id = "support_to_ground";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "legs, one leg with a base, a blob or the body below holding a part stably at a height";
  s.cost = 3.0;
  s.params = {
      ParamSpec::distribution("height", Dimension::kLength,
                              "height of the supported surface (or of the support's top) above "
                              "the support plane",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::quantity("ground_gap", Dimension::kLength, 0.03,
                          "largest height of a leg's lower end above the support plane, "
                          "counted from the band removed with the plane"),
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
      ParamSpec::number("min_panel_footprint_fraction", 1.0, 0.0, 1.0,
                        "a body that reaches the ground with a plate (a pedestal's base, panel "
                        "ends: they stand on their width) must hold this fraction of the "
                        "supported part's ground projection where it is less than the body "
                        "pattern's min_footprint_fraction"),
      ParamSpec::quantity("max_hanging_drop", Dimension::kLength, 0.0,
                          "deepest an upright face as wide as half the surface may hang from "
                          "it and end in mid-air (0: any): deeper, and ending more than "
                          "hanging_end_height above the ground, it is the side of a box "
                          "standing on something under the surface"),
      ParamSpec::quantity("hanging_end_height", Dimension::kLength, 0.3,
                          "height above the ground above which the lower end of a hanging "
                          "face is in mid-air (max_hanging_drop)"),
  };
  s.realizations = {
      {"legs",
       "N separate legs whose contact polygon contains the supported part's centre",
       {ParamSpec::integer("count", 4, 1, 12, "number of legs"),
        ParamSpec::integer("max_hidden", 0, 0, 2,
                           "how many of the legs may be out of the sensor's sight (counts 3 "
                           "and 4; at least two legs seen): their places are predicted from "
                           "the seen legs and must not have been seen empty"),
        ParamSpec::number("max_seen_free_fraction", 0.3, 0.0, 1.0,
                          "largest fraction of a hidden leg's column the sensor may have seen "
                          "free (seen through: no leg there)"),
        ParamSpec::number("hidden_leg_grade", 0.8, 0.0, 1.0,
                          "grade factor per hidden leg (a leg not seen is weaker evidence)")}},
      {"leg_with_base",
       "one central leg standing on a base (a star of sticks or a plate)",
       {ParamSpec::quantity("max_centre_offset", Dimension::kLength, 0.05,
                            "largest horizontal distance of the leg from the supported centre"),
        ParamSpec::quantity("hidden_base_radius", Dimension::kLength, 0.25,
                            "radius of the base assumed when none is seen and the leg ends in "
                            "the band removed with the support plane (a base that low is "
                            "removed with the floor); a swivel seat's star base is 0.6-0.7 m "
                            "across, a pedestal's foot 0.4-0.6 m: the smaller"),
        ParamSpec::quantity("min_hidden_base_height", Dimension::kLength, 0.01,
                            "a base is assumed unseen only where the band removed with the "
                            "support plane is at least this high: the thinnest bases (a steel "
                            "plate foot) are 1 cm; where less was removed it would be seen"),
        ParamSpec::number("hidden_base_grade", 0.5, 0.0, 1.0,
                          "grade factor for a base not seen (unseen evidence weighs half)")}},
      {"blob",
       "a blob of plates under the supported part (a couch, a pedestal)",
       {ParamSpec::number("min_footprint_fraction", 0.5, 0.0, 1.0,
                          "smallest fraction of the supported part's ground projection covered "
                          "by the blob's footprint")}},
      {"body",
       "the parts hanging below the supported part and joined to it, down to the ground "
       "(side panels, a plinth, an upholstered base, panel ends)",
       {ParamSpec::number("min_footprint_fraction", 0.5, 0.0, 1.0,
                          "smallest fraction of the supported part's ground projection covered "
                          "by the body's footprint"),
        ParamSpec::number(
            "max_seen_free_fraction", 0.3, 0.0, 1.0,
            "a seen contact mirrored through the supported part's centre "
            "(the unseen half of a symmetric body: an upholstered base's back edge, a far "
            "panel end) counts when the sensor saw at most this much of its "
            "column down to the ground free"),
        ParamSpec::quantity(
            "max_hidden_foot_height", Dimension::kLength, 0.0,
            "a body whose lowest point is at most this far above the ground gap, closed "
            "underneath, stands on feet the body hides (short feet set back under an "
            "upholstered base); 0: a body stands only on what reaches the ground")}},
  };
  s.cues_read = {cues::kSupportedSurface};
  s.cues_written = {cues::kSupportTop, cues::kSupportFootprint};
  s.implemented = true;
  return s;
}

namespace {

/// Most candidate legs considered per supported surface (closest tops first).
constexpr size_t kMaxLegCandidates = 12;
/// Most leg subsets graded per supported surface and pattern.
constexpr int kMaxCombinations = 2000;
/// A leg ending under the surface is extended up to it when at most this fraction of
/// the gap was seen free (without an occluded adjacency).
constexpr double kMaxSeenFreeGap = 0.3;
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

/// Census of the stretch of a leg's axis from `a` to `b` (object frame, m), as wide as
/// the leg (at least 2 cm: a thin leg's column still holds a few samples).
VolumeCensus censusAlongLeg(const RecognizerCall& call, const LegShape& l, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const double width = std::max(0.02, l.thickness);
  Eigen::Matrix3d axes;
  axes.col(2) = (l.top - l.bottom).normalized();
  axes.col(0) = axes.col(2).unitOrthogonal();
  axes.col(1) = axes.col(2).cross(axes.col(0));
  return censusBox(call.scan, call.space, 0.5 * (a + b), axes,
                   Eigen::Vector3d(width, width, (b - a).norm()), width / 3);
}

/// Most of a leg's unseen lower stretch that scan points may fill (the floor's band at
/// its bottom), so that a leg is never extended through another surface.
constexpr double kMaxFilledFootGap = 0.25;

/// A leg whose seen lower end is above the ground, extended along its axis down to the
/// ground when the sensor did not see that stretch (at most kMaxSeenFreeGap of it seen
/// free, at most kMaxFilledFootGap filled by scan points): its foot is behind something
/// in front of it, and the length the view cut short is a lower bound (DESIGN.md,
/// "Evidence, not absence"). nullopt when it was seen not to reach the ground, or
/// without a space oracle.
std::optional<LegShape> extendedToGround(const RecognizerCall& call, const LegShape& l) {
  const Eigen::Vector3d axis = l.top - l.bottom;
  if (!call.space || axis.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector3d foot = l.bottom - axis * (l.bottom.z() / axis.z());
  const VolumeCensus c = censusAlongLeg(call, l, foot, l.bottom);
  if (c.samples == 0 || c.freeFraction() > kMaxSeenFreeGap ||
      c.occupiedFraction() > kMaxFilledFootGap)
    return std::nullopt;
  LegShape out = l;
  out.length += (l.bottom - foot).norm();
  out.bottom = foot;
  return out;
}

/// Candidate legs ignoring the surface (ground, tilt, thickness); `need_ground` false
/// keeps legs whose lower end is above the ground (carried by a base). With
/// `need_ground`, a leg whose foot was not seen reaches the ground (extendedToGround).
std::vector<LegShape> legCandidates(const RecognizerCall& call, bool need_ground) {
  const ParamSet& P = call.params;
  std::vector<LegShape> out;
  for (const PrimitivePart& p : call.scan.parts)
    for (LegShape l : legShapes(call.scan, p)) {
      if (need_ground && l.bottom.z() > groundGapAt(call, l.bottom)) {
        const std::optional<LegShape> reaching = extendedToGround(call, l);
        if (!reaching) continue;
        l = *reaching;
      }
      if (l.tilt > P.number("max_leg_tilt")) continue;
      if (P.distribution("leg_thickness").grade(l.thickness) < kMinPropertyGrade) continue;
      out.push_back(l);
    }
  return out;
}

/// The legs reaching `surface`, closest tops first, at most kMaxLegCandidates.
std::vector<Candidate> legsReaching(const RecognizerCall& call, const Surface& surface,
                                    const std::vector<LegShape>& legs) {
  std::vector<Candidate> out;
  const double max_gap = call.params.number("max_top_gap");
  const std::vector<Eigen::Vector2d> under = convexHull(groundProjection(call.scan, surface.parts));
  // A top farther than max_gap from the surface's bounds is farther from all its points:
  // one box test per leg instead of a pass over the surface (clutter adds many legs).
  const Eigen::AlignedBox3d bounds = partsBounds(call.scan, surface.parts);
  std::map<int, int> legs_of;
  for (const LegShape& l : legs) ++legs_of[l.part];
  std::set<int> framed;
  for (const auto& [part, n] : legs_of)
    if (n > 1) framed.insert(part);
  for (const LegShape& l : legs) {
    if (contains(surface.parts, l.part)) continue;
    const double d = bounds.exteriorDistance(l.top) > max_gap
                         ? INFINITY
                         : distanceToParts(call.scan, l.top, surface.parts);
    if (d <= max_gap) {
      out.push_back({l, d});
      continue;
    }
    // A leg of a frame (a part holding several legs: legs and the rail joining them)
    // holds the surface through its rail: the part meeting the surface is the contact,
    // wherever the leg's own top stands (front legs ahead of a seat whose front edge
    // the segmentation gave to the rail).
    if (framed.count(l.part)) {
      const RelationResult r = connectedSets(call.scan, {l.part}, surface.parts, max_gap, false);
      if (r.holds && l.top.z() >= surface.shape.min_z - max_gap) {
        out.push_back({l, r.value});
        continue;
      }
    }
    // An occluded adjacency is the hypothesis that the leg goes on, unseen behind the
    // surface, up to it: the leg is extended along its axis to the surface.
    // So is a gap the sensor did not see through (the space oracle finds at most
    // kMaxSeenFreeGap of it free): the leg's top vanished behind the surface's front.
    bool occluded = false;
    for (int s : surface.parts)
      occluded |= partConnection(call.scan, l.part, s) == Connection::kOccluded;
    const Eigen::Vector3d axis = l.top - l.bottom;
    if (axis.z() <= 1e-6 || l.top.z() > surface.shape.min_z) continue;
    // Up to the seen surface's plane above the leg (never below its lowest point): the
    // board's underside, where the leg meets it, is hidden by the board itself, so the
    // contact the relations measure against the seen points lies on the surface.
    const Eigen::Vector3d& n = surface.shape.normal;
    double target_z = surface.shape.min_z;
    if (n.z() > 0.5)
      target_z = std::max(
          target_z,
          surface.shape.centroid.z() -
              (n.head<2>().dot(l.top.head<2>() - surface.shape.centroid.head<2>())) / n.z());
    LegShape extended = l;
    extended.top = l.top + axis * ((target_z - l.top.z()) / axis.z());
    if (!insideConvex(under, extended.top.head<2>(), max_gap)) continue;
    const double gap = (extended.top - l.top).norm();
    // A gap shorter than two sigma of depth noise at its range is not resolved by the
    // sensor: what it shows there is no evidence that the leg stops short.
    if (!occluded && gap <= 2 * call.scan.noiseAt(l.top)) occluded = true;
    if (!occluded && call.space) {
      const VolumeCensus c = censusAlongLeg(call, l, l.top, extended.top);
      occluded = c.samples > 0 && c.freeFraction() <= kMaxSeenFreeGap;
    }
    if (!occluded) continue;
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

std::string hangingFace(const RecognizerCall& call, const Surface& s,
                        const std::vector<int>& support);

/// The parts connected to `s` that are not its own, ascending.
std::vector<int> connectedTo(const SegmentedScan& scan, const Surface& s) {
  std::vector<int> out;
  for (const PartRelation& r : scan.relations) {
    if (r.connection != Connection::kConnected) continue;
    if (contains(s.parts, r.a) && !contains(s.parts, r.b)) out.push_back(r.b);
    if (contains(s.parts, r.b) && !contains(s.parts, r.a)) out.push_back(r.a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Common grading: a box's side hanging from the surface (whatever holds it: legs seen
/// below a box on a seat hold the seat, not the box's top), height, the stability tests,
/// the support_top cue.
void gradeSupport(HypothesisBuilder& b, const RecognizerCall& call, const Surface& surface,
                  const SupportGeometry& g, double centre_offset, double min_fraction) {
  const std::string box_side = hangingFace(call, surface, connectedTo(call.scan, surface));
  if (!b.require(box_side.empty(), box_side)) return;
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

/// Where the legs the sensor could not see would stand (xy, object frame, m), from the
/// `seen` legs' tops and the supported surface's `centre`: four legs with three seen —
/// the parallelogram's fourth corner, opposite the seen leg facing the longest side;
/// four with two seen — the two reflected through the centre; three with two seen — the
/// point that puts the legs' centroid on the centre. Empty for other counts.
std::vector<Eigen::Vector2d> hiddenLegPositions(const std::vector<Eigen::Vector2d>& seen, int count,
                                                const Eigen::Vector2d& centre) {
  const int hidden = count - int(seen.size());
  if (count == 4 && hidden == 1) {
    int corner = 0;
    double longest = -1;
    for (int k = 0; k < 3; ++k) {
      const double side = (seen[(k + 1) % 3] - seen[(k + 2) % 3]).norm();
      if (side > longest) longest = side, corner = k;
    }
    return {seen[(corner + 1) % 3] + seen[(corner + 2) % 3] - seen[corner]};
  }
  if (count == 4 && hidden == 2) return {2 * centre - seen[0], 2 * centre - seen[1]};
  if (count == 3 && hidden == 1) return {3 * centre - seen[0] - seen[1]};
  return {};
}

/// The lowest part of a hidden leg's column tested on its own (m): its foot, where a
/// leg meets the floor. A seen part above it (a leg that stops short) fills most of the
/// column, but the foot seen empty says nothing stands on the floor there; 5 cm is the
/// furniture's ground gap (a foot's seen end within it of the floor band counts).
constexpr double kHiddenFootHeight = 0.05;
/// The foot is seen empty when more than half of it is seen free: a leg that stops
/// short leaves all of its foot seen free where the view reaches it; a predicted place
/// a leg's width off the real leg sees the floor beside it through a third of the foot.
constexpr double kHiddenFootMaxFree = 0.5;

/// m, the top of the foot of a column from `z0` up to `z1` (heights, m): its lowest
/// quarter, at least kHiddenFootHeight, never above `z1`.
double footTop(double z0, double z1) {
  return std::min(z1, z0 + std::max(kHiddenFootHeight, (z1 - z0) / 4));
}

/// Whether two legs whose lower ends stand at `a` and `b` (xy, m) with thicknesses `ta`
/// and `tb` (m) stand on one spot: closer than max(2 cm, twice the thicker one's
/// thickness) — two faces or pieces of one leg, not two legs.
bool onSameSpot(const Eigen::Vector2d& a, double ta, const Eigen::Vector2d& b, double tb) {
  return (a - b).norm() < std::max(0.02, 2 * std::max(ta, tb));
}

/// The number of distinct spots the legs `cand` stand on (onSameSpot), counted greedily
/// in their order.
int distinctSpots(const std::vector<Candidate>& cand) {
  std::vector<const LegShape*> kept;
  for (const Candidate& c : cand) {
    bool same = false;
    for (const LegShape* k : kept)
      same |=
          onSameSpot(c.leg.bottom.head<2>(), c.leg.thickness, k->bottom.head<2>(), k->thickness);
    if (!same) kept.push_back(&c.leg);
  }
  return static_cast<int>(kept.size());
}

/// One legs hypothesis: the `chosen` seen legs plus `hidden` legs the sensor could not
/// see (their places predicted by hiddenLegPositions must be under the surface, apart
/// from the other legs, and not seen empty by the space oracle).
Hypothesis gradeLegs(const RecognizerCall& call, const Surface& s,
                     const std::vector<LegShape>& chosen, int hidden, const DesignPattern& pat,
                     int rank, double prior) {
  const ParamSet& P = call.params;
  const int count = int(pat.params.number("count"));
  std::vector<int> ids;  // one part may hold several legs (legShapes)
  for (const LegShape& l : chosen)
    if (!contains(ids, l.part)) ids.push_back(l.part);
  HypothesisBuilder b(ids, pat, rank, prior);
  b.record("supported_part", s.parts.front());
  b.record("hidden_legs", hidden);
  // Every leg's lower end (xy), seen and predicted, and its thickness (m).
  std::vector<Eigen::Vector2d> feet;
  std::vector<double> thick;
  double worst_grade = 2, worst_thickness = 0, mean_thickness = 0;
  for (const LegShape& l : chosen) {
    const double g = P.distribution("leg_thickness").grade(l.thickness);
    if (g < worst_grade) worst_grade = g, worst_thickness = l.thickness;
    feet.push_back(l.bottom.head<2>());
    thick.push_back(l.thickness);
    mean_thickness += l.thickness / double(chosen.size());
  }
  SupportGeometry g;
  for (const LegShape& l : chosen) {
    g.tops.push_back(l.top);
    g.connections.push_back(l.top.head<2>());
    g.footprint.push_back(l.top.head<2>());
    g.footprint.push_back(l.bottom.head<2>());
  }
  if (hidden > 0) {
    // A hidden leg mirrors the seen ones at both ends: its top completes their tops'
    // layout, its foot their feet's (splayed legs stand wider than they meet the seat).
    // The surface's centre is known two ways, both biased by what the view misses: the
    // centroid of its seen points and the centre of their bounding rectangle. The places
    // follow from either; the leg may stand anywhere between the two predictions.
    const Eigen::Vector2d centre_a = s.shape.centroid.head<2>();
    const Eigen::Vector2d centre_b = s.shape.box_center.head<2>();
    const std::vector<Eigen::Vector2d> places = hiddenLegPositions(g.connections, count, centre_a);
    const std::vector<Eigen::Vector2d> places_b =
        hiddenLegPositions(g.connections, count, centre_b);
    // Legs splay symmetrically: their feet's layout has the same centre as their tops'.
    const std::vector<Eigen::Vector2d> seen_feet(feet.begin(), feet.end());
    const std::vector<Eigen::Vector2d> foot_places = hiddenLegPositions(seen_feet, count, centre_a);
    const std::vector<Eigen::Vector2d> foot_places_b =
        hiddenLegPositions(seen_feet, count, centre_b);
    const std::vector<Eigen::Vector2d> under = convexHull(groundProjection(call.scan, s.parts));
    // Hidden legs mirror the seen ones: where those stand outside the surface seen (an
    // armchair's frame wider than its inset seat), the hidden ones may stand as far out,
    // with the same slack.
    double overhang = 0;
    for (const LegShape& l : chosen)
      overhang = std::max(overhang, signedDistanceConvex(under, l.top.head<2>()));
    const double outside = P.number("max_top_gap") + overhang;
    const double max_seen_free = pat.params.number("max_seen_free_fraction");
    for (size_t k = 0; k < places.size() && b.ok(); ++k) {
      Eigen::Vector2d xy = places[k];
      char where[64];
      std::snprintf(where, sizeof where, "(%.2f, %.2f) m", xy.x(), xy.y());
      if (!b.require(insideConvex(under, xy, outside), std::string("the hidden leg's place ") +
                                                           where +
                                                           " is not under the supported surface"))
        break;
      if (!b.require(call.space != nullptr,
                     "a hidden leg needs a space oracle to check that its place was not seen"))
        break;
      // The column the leg would fill, from its foot above the removed ground band to
      // its top just under the surface: seen through, there is no leg. Of the columns
      // from the first prediction to the second (three along the way) that lie under the
      // surface, the one least seen free for its bounds decides (each fraction over its
      // bound, the larger of the two): a leg in any of them is what the evidence allows.
      const Eigen::Vector2d fxy_a = k < foot_places.size() ? foot_places[k] : xy;
      const Eigen::Vector2d fxy_b = k < foot_places_b.size() ? foot_places_b[k] : fxy_a;
      const Eigen::Vector2d xy_a = xy, xy_b = k < places_b.size() ? places_b[k] : xy;
      const double width = std::max(0.02, mean_thickness);
      VolumeCensus c;
      double foot_free = 0, best_score = INFINITY;
      Eigen::Vector2d fxy = fxy_a;
      for (double t : {0.0, 0.5, 1.0}) {
        const Eigen::Vector2d top_at = xy_a + t * (xy_b - xy_a);
        const Eigen::Vector2d foot_at = fxy_a + t * (fxy_b - fxy_a);
        if (t > 0 && (top_at - xy_a).norm() < 1e-3) break;  // one prediction: one column
        if (t > 0 && !insideConvex(under, top_at, outside)) continue;
        const Eigen::Vector3d foot(foot_at.x(), foot_at.y(), 0);
        const double z0 = call.scan.removedHeightAt(foot) + 0.01;
        const double z1 = s.shape.min_z - 0.02;
        VolumeCensus here, foot_census;
        if (z1 > z0) {
          // the leg's axis from (foot, z = 0) to (top, z = min_z), cut to [z0, z1]
          const Eigen::Vector3d a(foot_at.x(), foot_at.y(), 0),
              e(top_at.x(), top_at.y(), s.shape.min_z);
          const auto box = [&](double from, double to) {
            const Eigen::Vector3d lo = a + (e - a) * (from / e.z()),
                                  hi = a + (e - a) * (to / e.z());
            Eigen::Matrix3d axes;
            axes.col(2) = (hi - lo).normalized();
            axes.col(0) = axes.col(2).unitOrthogonal();
            axes.col(1) = axes.col(2).cross(axes.col(0));
            return censusBox(call.scan, call.space, 0.5 * (lo + hi), axes,
                             Eigen::Vector3d(width, width, (hi - lo).norm()), width / 3);
          };
          here = box(z0, z1);
          // A leg stands on the floor: the foot of the column (its lowest quarter, at
          // least kHiddenFootHeight) seen empty is a leg ending above the floor, however
          // much of the column above it a seen part fills.
          foot_census = box(z0, footTop(z0, z1));
        }
        const double score = std::max(here.freeFraction() / std::max(max_seen_free, 1e-9),
                                      foot_census.freeFraction() / kHiddenFootMaxFree);
        if (score < best_score) {
          best_score = score;
          c = here;
          foot_free = foot_census.freeFraction();
          xy = top_at;
          fxy = foot_at;
        }
      }
      std::snprintf(where, sizeof where, "(%.2f, %.2f) m", xy.x(), xy.y());
      b.record("hidden_leg_seen_free_fraction", c.freeFraction());
      char seen[160];
      std::snprintf(seen, sizeof seen,
                    " was seen empty: %.0f%% of its column is free space (at most %.0f%%)",
                    100 * c.freeFraction(), 100 * max_seen_free);
      if (!b.require(c.freeFraction() <= max_seen_free,
                     std::string("the place of a hidden leg ") + where + seen))
        break;
      b.record("hidden_leg_foot_seen_free_fraction", foot_free);
      std::snprintf(seen, sizeof seen,
                    " was seen empty at the floor: %.0f%% of the column's foot is free space (at "
                    "most %.0f%%)",
                    100 * foot_free, 100 * kHiddenFootMaxFree);
      if (!b.require(foot_free <= kHiddenFootMaxFree,
                     std::string("the place of a hidden leg ") + where + seen))
        break;
      feet.push_back(fxy);
      thick.push_back(mean_thickness);
      const Eigen::Vector3d top(xy.x(), xy.y(), s.shape.min_z);
      g.tops.push_back(top);
      g.connections.push_back(xy);
      g.footprint.push_back(xy);
    }
    b.factor("hidden_legs", std::pow(pat.params.number("hidden_leg_grade"), hidden),
             std::to_string(hidden) + " hidden legs grade too low");
  }
  // Distinct legs: lower ends apart.
  for (size_t i = 0; i < feet.size() && b.ok(); ++i)
    for (size_t j = i + 1; j < feet.size(); ++j) {
      const auto name = [&](size_t k) {
        return k < chosen.size() ? std::to_string(chosen[k].part) : std::string("hidden");
      };
      if (!b.require(!onSameSpot(feet[i], thick[i], feet[j], thick[j]),
                     "legs " + name(i) + " and " + name(j) + " stand on the same spot"))
        break;
    }
  if (b.ok()) {
    b.measure("leg_thickness", worst_thickness, P.distribution("leg_thickness"));
    gradeSupport(b, call, s, g, 0.0, P.number("min_support_fraction"));
  }
  return b.finish();
}

void proposeLegs(const RecognizerCall& call, const std::vector<Surface>& surfs,
                 std::vector<Hypothesis>& out) {
  const std::vector<LegShape> legs = legCandidates(call, true);
  forPatterns(call, "legs", [&](const DesignPattern& pat, int rank, double prior) {
    const int count = int(pat.params.number("count"));
    const int max_hidden = std::min(int(pat.params.number("max_hidden")), count - 2);
    for (const Surface& s : surfs) {
      const std::vector<Candidate> cand = legsReaching(call, s, legs);
      const int spots = distinctSpots(cand);
      for (int hidden = 0; hidden <= std::max(0, max_hidden); ++hidden) {
        const int seen = count - hidden;
        if (int(cand.size()) < seen) continue;
        // A leg is inferred hidden only where the seen ones are too few: with legs seen on
        // as many spots as the pattern has, a hidden leg would stand in for one the scan
        // shows (pieces and faces of one leg stand on one spot).
        if (hidden > 0 && spots >= count) continue;
        std::vector<int> pick(seen);
        for (int i = 0; i < seen; ++i) pick[i] = i;
        int combos = 0;
        for (;;) {
          if (++combos > kMaxCombinations) break;
          std::vector<LegShape> chosen;
          for (int i : pick) chosen.push_back(cand[i].leg);
          out.push_back(gradeLegs(call, s, chosen, hidden, pat, rank, prior));
          // next combination (lexicographic)
          int i = seen - 1;
          while (i >= 0 && pick[i] == int(cand.size()) - seen + i) --i;
          if (i < 0) break;
          ++pick[i];
          for (int j = i + 1; j < seen; ++j) pick[j] = pick[j - 1] + 1;
        }
      }
    }
  });
}

/// The footprint of a column's base holds the disc of this fraction of its farthest
/// seen point's distance from the column's foot: the polygon of a star's arm tips holds
/// cos(180 deg / arms) of their reach, 0.71 for four arms, 0.81 for five (a
/// swivel seat's, BIFMA X5.1); a disc holds all of it.
constexpr double kSymmetricBaseFootprint = 0.7;

/// m, the farthest ground-projected distance of `base`'s points from `foot` (xy).
double baseReach(const SegmentedScan& scan, const std::vector<int>& base,
                 const Eigen::Vector2d& foot) {
  double reach = 0;
  for (int id : base)
    for (int k : scan.parts[id].point_indices)
      reach = std::max(reach, (scan.points[k].head<2>() - foot).norm());
  return reach;
}

/// Appends 12 points of the circle of `radius` (m) around `centre` (xy) to `footprint`.
void addDisc(const Eigen::Vector2d& centre, double radius,
             std::vector<Eigen::Vector2d>* footprint) {
  for (int k = 0; k < 12; ++k)
    footprint->push_back(centre +
                         radius * Eigen::Vector2d(std::cos(k * M_PI / 6), std::sin(k * M_PI / 6)));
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
          if (p.min_z > groundGapAt(call, p)) continue;
          if (distanceToParts(call.scan, c.leg.bottom, {p.id}) > P.number("max_top_gap")) continue;
          base.push_back(p.id);
        }
        std::vector<int> ids = base;
        ids.push_back(c.leg.part);
        HypothesisBuilder b(ids, pat, rank, prior);
        b.record("supported_part", s.parts.front());
        b.record("base_parts", double(base.size()));
        if (b.require(!base.empty() || c.leg.bottom.z() <= groundGapAt(call, c.leg.bottom),
                      "the leg's lower end is " + formatSi(c.leg.bottom.z(), Dimension::kLength) +
                          " above the ground (" + groundGapText(call, c.leg.bottom) +
                          ") and no base carries it")) {
          b.measure("leg_thickness", c.leg.thickness, P.distribution("leg_thickness"));
          SupportGeometry g = supportGeometry(call.scan, base);
          g.connections = {c.leg.top.head<2>()};
          g.tops = {c.leg.top};
          g.footprint.push_back(c.leg.bottom.head<2>());
          const std::size_t seen_points = g.footprint.size();
          if (!base.empty()) {
            // A column's base is symmetric about it (a star or a disc): the arms or the
            // rim the sensor missed stand where the seen ones do, rotated.
            const double reach = baseReach(call.scan, base, c.leg.bottom.head<2>());
            b.record("base_reach", reach);
            addDisc(c.leg.bottom.head<2>(), kSymmetricBaseFootprint * reach, &g.footprint);
          } else if (call.scan.removedHeightAt(c.leg.bottom) >=
                     pat.params.number("min_hidden_base_height")) {
            // The leg ends in the band removed with the floor: a base that low was removed
            // with it, unseen rather than absent. Its footprint is the pattern's disc.
            addDisc(c.leg.bottom.head<2>(), pat.params.number("hidden_base_radius"), &g.footprint);
            b.factor("hidden_base", pat.params.number("hidden_base_grade"),
                     "no base seen: it would lie in the band removed with the support plane");
          }
          if (g.footprint.size() > seen_points) {  // the base's disc, for supports_stably
            Cue foot;
            foot.id = cues::kSupportFootprint;
            for (std::size_t k = seen_points; k < g.footprint.size(); ++k)
              foot.points.push_back(Eigen::Vector3d(g.footprint[k].x(), g.footprint[k].y(), 0));
            b.addCue(foot);
          }
          gradeSupport(b, call, s, g, pat.params.number("max_centre_offset"),
                       P.number("min_support_fraction"));
        }
        out.push_back(b.finish());
      }
  });
}

/// An upright face is at least this steep (rad from level): a box's side, a panel; two
/// sides the segmentation merged across their crease tilt half-way, 45 deg.
constexpr double kHangingFaceMinTilt = 0.7854;
/// ... and at least this fraction of the surface's shorter side wide: a box's side spans
/// the box; a leg's upper piece the segmentation cut off is narrow.
constexpr double kHangingFaceMinWidth = 0.5;

/// Height (m) of a wide face's slabs for wideFaceBottom: three rows of a Kinect at 3.5 m
/// (6 mm pixels), so that a slab's width is measured on a few rows of points.
constexpr double kFaceSlab = 0.02;

/// The lowest height (m, object frame) down to which upright plate `p` is at least
/// `min_width` wide, slab by slab (kFaceSlab) from its top: a box's side merged with the
/// leg or apron below it ends where it narrows to them. Slabs with fewer than 3 points (a
/// piece hidden behind a leg) neither end it nor extend it. p.min_z when it never narrows.
double wideFaceBottom(const SegmentedScan& scan, const PrimitivePart& p, double min_width) {
  Eigen::Vector3d across = p.direction.cross(Eigen::Vector3d::UnitZ());
  if (across.norm() < 1e-9) return p.min_z;
  across.normalize();
  const int slabs = std::max(1, int(std::ceil((p.max_z - p.min_z) / kFaceSlab)));
  std::vector<double> lo(slabs, INFINITY), hi(slabs, -INFINITY);
  std::vector<int> count(slabs, 0);
  for (int i : p.point_indices) {
    const Eigen::Vector3d& q = scan.points[i];
    const int k = std::clamp(int((p.max_z - q.z()) / kFaceSlab), 0, slabs - 1);
    const double t = q.dot(across);
    lo[k] = std::min(lo[k], t);
    hi[k] = std::max(hi[k], t);
    ++count[k];
  }
  double bottom = p.max_z;
  for (int k = 0; k < slabs; ++k) {
    if (count[k] < 3) continue;
    if (hi[k] - lo[k] < min_width) break;
    bottom = std::max(p.min_z, p.max_z - (k + 1) * kFaceSlab);
  }
  return bottom;
}

/// Why `s` is the top of a box standing on something rather than a surface its support
/// carries (empty: it is not): a plate among `support` hanging from the surface (its top
/// within max_top_gap of it), upright and wide (kHangingFaceMin*), ending more than
/// max_hanging_drop below the surface and more than hanging_end_height above the ground.
std::string hangingFace(const RecognizerCall& call, const Surface& s,
                        const std::vector<int>& support) {
  const ParamSet& P = call.params;
  const double max_drop = P.number("max_hanging_drop");
  if (max_drop <= 0) return {};
  const double width = std::min(s.shape.extents(0), s.shape.extents(1));
  for (int id : support) {
    const PrimitivePart& p = call.scan.parts[id];
    // a plate's direction is its normal: the plate's tilt is the normal's from up
    if (p.kind != PartKind::kPlate || tiltFromUp(p.direction) < kHangingFaceMinTilt) continue;
    if (p.extents(0) < kHangingFaceMinWidth * width) continue;
    if (p.max_z < s.shape.min_z - P.number("max_top_gap")) continue;
    // A face reaching the floor may be a box's side merged with a leg or an apron below
    // it: it ends where it narrows to them (a face ending higher is read whole: its
    // narrow slabs may be where the box hides it).
    const double bottom = p.min_z <= P.number("hanging_end_height")
                              ? wideFaceBottom(call.scan, p, kHangingFaceMinWidth * width)
                              : p.min_z;
    const double drop = s.shape.min_z - bottom;
    if (drop <= max_drop || bottom <= P.number("hanging_end_height")) continue;
    return "upright face " + std::to_string(id) + " hangs " + formatSi(drop, Dimension::kLength) +
           " from the surface and ends " + formatSi(bottom, Dimension::kLength) +
           " above the ground (deeper than max_hanging_drop " +
           formatSi(max_drop, Dimension::kLength) + ", higher than hanging_end_height " +
           formatSi(P.number("hanging_end_height"), Dimension::kLength) +
           "): the surface is the top of a box standing on something";
  }
  return {};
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
        const PrimitivePart* lowest = &call.scan.parts[support.front()];
        for (int id : support)
          if (call.scan.parts[id].min_z < lowest->min_z) lowest = &call.scan.parts[id];
        const Eigen::Vector3d bottom(lowest->centroid.x(), lowest->centroid.y(), lowest->min_z);
        const std::string box_side = hangingFace(call, s, support);
        b.require(box_side.empty(), box_side);
        if (b.ok() &&
            b.require(lowest->min_z <= groundGapAt(call, bottom),
                      "the blob's lowest point is " + formatSi(lowest->min_z, Dimension::kLength) +
                          " above the ground (" + groundGapText(call, bottom) + ")"))
          gradeSupport(b, call, s, supportGeometry(call.scan, support), 0.0,
                       pat.params.number("min_footprint_fraction"));
        out.push_back(b.finish());
      }
  });
}

/// True when `p` (object frame, m) lies under the rectangle of `s` in ground projection.
bool underSurface(const Surface& s, const Eigen::Vector3d& p) {
  const Eigen::Vector2d d = (p - s.shape.box_center).head<2>();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d axis = s.shape.axes.col(k).head<2>();
    if (axis.norm() < 1e-9) return false;
    if (std::abs(d.dot(axis.normalized())) > 0.5 * s.shape.extents(k)) return false;
  }
  return true;
}

/// The parts hanging below `s` (lowest point more than `drop` under the surface's) that
/// are joined to it or its rims through connected parts hanging below it too, or that
/// pass behind one of them (occluded) with their centroid under the surface: a pedestal
/// whose top the surface's front edge hides. Ascending ids.
std::vector<int> bodyBelow(const SegmentedScan& scan, const Surface& s, double drop) {
  const auto hangs = [&](int id) {
    return !contains(s.parts, id) && scan.parts[id].min_z < s.shape.min_z - drop;
  };
  const auto joins = [&](const PartRelation& r, int w) {
    return r.connection == Connection::kConnected ||
           (r.connection == Connection::kOccluded && underSurface(s, scan.parts[w].centroid));
  };
  std::vector<int> body, frontier = s.parts;
  std::vector<char> taken(scan.parts.size(), 0);
  // The surface's rims and edges (connected parts no higher than it, hanging less than
  // `drop`) belong to it: what hangs from them hangs from the surface.
  for (const PartRelation& r : scan.relations) {
    if (r.connection != Connection::kConnected) continue;
    for (const auto& [v, w] : {std::pair{r.a, r.b}, std::pair{r.b, r.a}})
      if (contains(s.parts, v) && !contains(s.parts, w) && !contains(frontier, w) && !hangs(w) &&
          scan.parts[w].max_z <= s.shape.max_z + drop)
        frontier.push_back(w);
  }
  while (!frontier.empty()) {
    const int v = frontier.back();
    frontier.pop_back();
    for (const PartRelation& r : scan.relations) {
      if (r.a != v && r.b != v) continue;
      const int w = r.a == v ? r.b : r.a;
      if (w < 0 || w >= int(taken.size()) || taken[w] || !hangs(w) || !joins(r, w)) continue;
      taken[w] = 1;
      body.push_back(w);
      frontier.push_back(w);
    }
  }
  std::sort(body.begin(), body.end());
  return body;
}

/// A level part in the body with at least this fraction of the surface's area is a
/// surface the object rests on (a box on a seat), not what holds it: a support's level
/// faces are rails and rims, strips far smaller than what they carry.
constexpr double kMaxLevelFaceFraction = 0.5;
/// A part of any kind is level when its height range is at most this fraction of its
/// second extent (its width: a long upright panel is not level): tan 20 deg, the
/// seat-tilt spread of the furniture classes.
constexpr double kLevelHeightRatio = 0.36;
/// A grounded part of a body holds the surface only if it rises to at least this
/// fraction of the surface's lowest height: legs, panels, an upholstered base do, and so
/// do the lower pieces of a leg the segmentation cut; a part lying on the floor rises
/// only its own thickness, a few cm (a quarter of a seat's height is 10 cm or more).
constexpr double kMinRiseFraction = 0.25;
/// ... or, a stick, rises more than this many times its width: one lying on the floor
/// spans in height only its cross-section (its width, and depth noise of a few mm).
constexpr double kMinFootRiseWidths = 2.0;
/// Side (m) of the column tested under a mirrored contact, where the body may stand
/// unseen: a leg's width, as for a hidden leg's column.
constexpr double kHiddenColumnWidth = 0.04;
/// A body seen open underneath (more than this fraction of the columns under the surface
/// seen free: the floor seen between legs) stands only where it is seen or mirrored; a
/// closed one (an upholstered base, a plinth) also where the sensor could not see.
constexpr double kMaxOpenColumns = 0.1;

/// Census of the column under surface `s` at `xy` (m), a leg's width wide, from just
/// above the band removed with the floor to 2 cm under the surface (with `foot_only`,
/// only its foot: its lowest quarter, at least kHiddenFootHeight, as for a hidden leg);
/// empty (no samples) where that leaves nothing.
/// `candidates`: the scan points (indices) that may lie in such a column (pointsUnder).
VolumeCensus columnUnder(const RecognizerCall& call, const Surface& s, const Eigen::Vector2d& xy,
                         const std::vector<int>& candidates, bool foot_only = false,
                         double top = std::numeric_limits<double>::infinity()) {
  const double z0 = call.scan.removedHeightAt(Eigen::Vector3d(xy.x(), xy.y(), 0)) + 0.01;
  double z1 = std::min(top, s.shape.min_z - 0.02);
  if (z1 <= z0) return {};
  if (foot_only) z1 = footTop(z0, z1);
  return censusBoxAmong(call.scan, call.space, Eigen::Vector3d(xy.x(), xy.y(), 0.5 * (z0 + z1)),
                        Eigen::Matrix3d::Identity(),
                        Eigen::Vector3d(kHiddenColumnWidth, kHiddenColumnWidth, z1 - z0),
                        kHiddenColumnWidth / 3, candidates);
}

/// True when a body may stand unseen at `xy` under `s`: its column holds samples, at
/// most `max_free` of them seen free, and its foot is not seen empty (at most
/// kHiddenFootMaxFree free: a panel or a leg that stops short of the floor leaves it so).
bool mayStandUnseen(const RecognizerCall& call, const Surface& s, const Eigen::Vector2d& xy,
                    const std::vector<int>& candidates, double max_free) {
  const VolumeCensus c = columnUnder(call, s, xy, candidates);
  if (c.samples == 0 || c.freeFraction() > max_free) return false;
  return columnUnder(call, s, xy, candidates, true).freeFraction() <= kHiddenFootMaxFree;
}

/// The scan points under surface `s` (below its lowest point) whose xy lies within a
/// column's width of the box round `places` (m): all a columnUnder there can hold.
std::vector<int> pointsUnder(const RecognizerCall& call, const Surface& s,
                             const std::vector<Eigen::Vector2d>& places) {
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& q : places) box.extend(q);
  std::vector<int> out;
  if (box.isEmpty()) return out;
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(kHiddenColumnWidth);
  box.extend(box.min() - pad);
  box.extend(box.max() + pad);
  for (size_t i = 0; i < call.scan.points.size(); ++i) {
    const Eigen::Vector3d& q = call.scan.points[i];
    if (q.z() <= s.shape.min_z && box.contains(q.head<2>())) out.push_back(int(i));
  }
  return out;
}

void proposeBody(const RecognizerCall& call, const std::vector<Surface>& surfs,
                 std::vector<Hypothesis>& out) {
  const ParamSet& P = call.params;
  forPatterns(call, "body", [&](const DesignPattern& pat, int rank, double prior) {
    for (const Surface& s : surfs) {
      const std::vector<int> body = bodyBelow(call.scan, s, P.number("max_top_gap"));
      if (body.empty()) continue;
      HypothesisBuilder b(body, pat, rank, prior);
      b.record("supported_part", s.parts.front());
      b.record("body_parts", double(body.size()));
      const std::string box_side = hangingFace(call, s, body);
      b.require(box_side.empty(), box_side);
      // Only the parts that reach the ground hold the surface up (a leg ending above
      // the floor hangs from it): they give the connections and the footprint.
      std::vector<int> grounded;
      for (int id : body) {
        const PrimitivePart& p = call.scan.parts[id];
        // ... and rise toward it: a part lying on the floor (a stick that touches a leg,
        // a rug) carries nothing up, and its points along the floor are no footprint.
        // A stick sloping up from the floor more than twice its width (a base's foot
        // rising to its hub) is no stick lying on it, which spans its own width.
        const bool rises =
            p.max_z >= kMinRiseFraction * s.shape.min_z ||
            (p.kind == PartKind::kStick && p.max_z - p.min_z > kMinFootRiseWidths * p.extents(1));
        if (p.min_z <= groundGapAt(call, p) && rises) grounded.push_back(id);
        // A face: a plate or a flat strip (a board the segmentation calls a stick). A
        // deformed stick is no face to rest on however flat its bounds: a bent frame, or
        // aprons wrapping a corner, which in plan are as wide as long.
        const bool face = p.kind == PartKind::kPlate || isFlatStrip(p);
        const bool level = face && p.max_z - p.min_z <= kLevelHeightRatio * p.extents(1);
        if (b.ok() && level)
          b.require(p.area < kMaxLevelFaceFraction * s.shape.area,
                    "the surface rests on level part " + std::to_string(id) + " (" +
                        formatSi(p.area, Dimension::kArea) + ", the surface " +
                        formatSi(s.shape.area, Dimension::kArea) + "): an object on a surface");
      }
      // A body that floats above the ground band by at most max_hidden_foot_height may
      // stand on feet it hides: only the columns under it, below its lowest point, are
      // tested (the closed-body test below), and only where the sensor could not see.
      // `floating`: that lowest point (m) when so, else infinity.
      double floating = std::numeric_limits<double>::infinity();
      if (b.ok() && grounded.empty()) {
        const PrimitivePart* lowest = &call.scan.parts[body.front()];
        for (int id : body)
          if (call.scan.parts[id].min_z < lowest->min_z) lowest = &call.scan.parts[id];
        const Eigen::Vector3d bottom(lowest->centroid.x(), lowest->centroid.y(), lowest->min_z);
        const double max_foot = pat.params.number("max_hidden_foot_height");
        if (lowest->min_z <= groundGapAt(call, bottom))
          b.require(false,
                    "what of the body reaches the ground lies on it: no part there rises "
                    "to a quarter of the surface's height, nor a stick twice its width");
        else if (call.space && max_foot > 0 &&
                 lowest->min_z <= groundGapAt(call, bottom) + max_foot)
          floating = lowest->min_z;
        else
          b.require(false,
                    "the body's lowest point is " + formatSi(lowest->min_z, Dimension::kLength) +
                        " above the ground (" + groundGapText(call, bottom) +
                        (max_foot > 0
                             ? " + max_hidden_foot_height " + formatSi(max_foot, Dimension::kLength)
                             : std::string()) +
                        ")");
      }
      if (b.ok()) {
        // It stands where it meets the ground: the connections and the footprint are the
        // hull of its grounded parts' points within the ground gap (a leg's foot, a
        // panel's lower edge), not of their tops — an L of leg and seat rim meets the
        // seat all along its rim but stands on one foot. A body is joined to the surface
        // (connected parts) and carries it straight up: the support_top cue the
        // supports_stably relation reads is that hull carried up to the surface.
        std::vector<Eigen::Vector2d> contacts;
        for (int id : grounded)
          for (int i : call.scan.parts[id].point_indices) {
            const Eigen::Vector3d& q = call.scan.points[i];
            if (q.z() <= groundGapAt(call, q)) contacts.push_back(q.head<2>());
          }
        // Furniture stands symmetrically: where the seen contacts do not hold the surface,
        // the unseen half mirrors them through the centre of the surface's outline (a
        // upholstered base's back edge its front, a far panel end its near one), as hidden legs
        // mirror the seen ones. A mirrored place counts when it lies under the surface (or
        // overhangs it as much as its seen counterpart) and its column down to the ground
        // was not seen free; the grade drops by half the share of contacts so inferred
        // (DESIGN.md, "Evidence, not absence").
        std::vector<Eigen::Vector2d> seen = convexHull(contacts);
        const std::vector<Eigen::Vector2d> projection = groundProjection(call.scan, s.parts);
        // The footprint is extended (mirrored, unseen) until it holds min_footprint_fraction;
        // the final test asks less of a body that reaches the ground with a plate (a
        // pedestal's base, a panel end), which stands on that plate's full width: one of
        // sticks alone (legs and rails) must hold more, lest it pass for legs the legs
        // realizations, which count legs, would not accept.
        const double min_fraction = pat.params.number("min_footprint_fraction");
        bool panel = false;
        for (int id : grounded) panel = panel || call.scan.parts[id].kind == PartKind::kPlate;
        const double final_fraction =
            panel ? std::min(min_fraction, P.number("min_panel_footprint_fraction")) : min_fraction;
        const StabilityResult alone =
            assessStability(seen, seen, s.shape.centroid.head<2>(), projection, 0.0, min_fraction);
        const bool held = alone.stable && alone.centre_margin >= P.number("min_centre_margin");
        if (!held && call.space && !seen.empty()) {
          const std::vector<Eigen::Vector2d> under = convexHull(projection);
          // the centre of the surface's outline, not of its seen points; a place mirrored
          // through the seen points' centroid is tried too (the outline's centre shifts
          // where the sensor saw only part of it), as for hidden legs
          const Eigen::Vector2d centres[2] = {polygonCentroid(under), s.shape.centroid.head<2>()};
          std::vector<Eigen::Vector2d> places;
          for (const Eigen::Vector2d& p : seen)
            for (const Eigen::Vector2d& c : centres) places.push_back(2 * c - p);
          const std::vector<int> candidates = pointsUnder(call, s, places);
          int mirrored = 0;
          for (const Eigen::Vector2d& p : seen) {
            // as far outside the surface as the seen contact is (a frame wider than its
            // mattress), within max_top_gap
            const double overhang = std::max(0.0, signedDistanceConvex(under, p));
            for (const Eigen::Vector2d& c : centres) {
              const Eigen::Vector2d xy = 2 * c - p;
              if (!insideConvex(under, xy, P.number("max_top_gap") + overhang)) continue;
              if (!mayStandUnseen(call, s, xy, candidates,
                                  pat.params.number("max_seen_free_fraction")))
                continue;
              contacts.push_back(xy);
              ++mirrored;
              break;
            }
          }
          const double share = double(mirrored) / double(seen.size());
          b.record("mirrored_contact_fraction", share);
          if (mirrored > 0)
            b.factor("mirrored_contacts", 1 - 0.5 * share,
                     "the body stands unseen on too many mirrored contacts");
        }
        // A body closed underneath (at most kMaxOpenColumns of the columns under the
        // surface seen free: an upholstered base, a plinth, a frame under a mattress) may stand
        // anywhere under it the sensor could not see down to; a body the floor was seen through
        // (legs, a frame) stands only where it was seen or mirrored. The grade drops by
        // half the share of the surface so taken.
        std::vector<Eigen::Vector2d> hull = convexHull(contacts);
        const StabilityResult mirrored_alone =
            assessStability(hull, hull, s.shape.centroid.head<2>(), projection, 0.0, min_fraction);
        if (call.space && !(mirrored_alone.stable &&
                            mirrored_alone.centre_margin >= P.number("min_centre_margin"))) {
          const std::vector<Eigen::Vector2d> columns = groundProjection(call.scan, s.parts, 6);
          const std::vector<int> candidates = pointsUnder(call, s, columns);
          std::vector<Eigen::Vector2d> unseen;
          int open = 0;
          for (const Eigen::Vector2d& xy : columns) {
            const VolumeCensus c = columnUnder(call, s, xy, candidates, false, floating - 0.01);
            if (c.samples == 0) continue;
            if (c.freeFraction() > pat.params.number("max_seen_free_fraction"))
              ++open;
            else
              unseen.push_back(xy);
          }
          const double open_fraction = double(open) / double(std::max<size_t>(1, columns.size()));
          b.record("open_column_fraction", open_fraction);
          // Feet hidden under a floating body stand where the sensor did not see under
          // it: the floor is seen under its edges (to the gap's height over the ray's
          // slope), and the stability test decides whether the rest holds it.
          const bool hidden_feet = std::isfinite(floating);
          if ((open_fraction <= kMaxOpenColumns || hidden_feet) && !unseen.empty()) {
            contacts.insert(contacts.end(), unseen.begin(), unseen.end());
            const double share = double(unseen.size()) / double(columns.size());
            b.record("unseen_footprint_fraction", share);
            b.factor("unseen_footprint", 1 - 0.5 * share,
                     "the body stands unseen under too much of the surface");
          } else if (hidden_feet) {
            b.require(false, "the body's lowest point is " +
                                 formatSi(floating, Dimension::kLength) +
                                 " above the ground and the floor was seen under all of it: "
                                 "no feet hide under it");
          }
        }
        SupportGeometry g;
        g.connections = convexHull(contacts);
        g.footprint = g.connections;
        // A contact outside the surface's outline (a frame wider than its mattress)
        // carries it at the outline: moved toward the outline's centre until inside.
        const std::vector<Eigen::Vector2d> outline = convexHull(projection);
        const Eigen::Vector2d middle = polygonCentroid(outline);
        for (const Eigen::Vector2d& c : g.connections) {
          Eigen::Vector2d at = c;
          if (outline.size() >= 3 && signedDistanceConvex(outline, c) > 0) {
            double in = 0, beyond = 1;  // fractions of the way from the centre to c
            for (int k = 0; k < 20; ++k) {
              const double mid = 0.5 * (in + beyond);
              (signedDistanceConvex(outline, middle + mid * (c - middle)) > 0 ? beyond : in) = mid;
            }
            at = middle + in * (c - middle);
          }
          // at the surface's plane there (its underside's points hide behind its top)
          const Eigen::Vector3d& n = s.shape.normal;
          const double z =
              n.z() > 0.5
                  ? s.shape.centroid.z() - n.head<2>().dot(at - s.shape.centroid.head<2>()) / n.z()
                  : s.shape.min_z;
          g.tops.emplace_back(at.x(), at.y(), z);
        }
        gradeSupport(b, call, s, g, 0.0, final_fraction);
      }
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
  proposeBody(call, surfs, out);
  return finishHypotheses(std::move(out));
}

/// s = sticks whose lower end is within ground_gap (and, with a supported_surface cue,
/// whose top is within max_top_gap + 5 cm of the surface's height); n_h = Σ over legs
/// patterns of C(min(s, kMaxLegCandidates), N) (and, when that minimum is below N, of
/// C(·, N − h) for the h hidden legs allowed) + s (leg_with_base) + blobs (blob) + the
/// surfaces with a connected part (body: one per surface; the cue's, or every plate).
double estimateSupportToGround(const RecognizerCall& call) {
  const Cue* surface = call.cues.find(cues::kSupportedSurface);
  int s = 0;
  for (const PrimitivePart& p : call.scan.parts) {
    if (p.kind != PartKind::kStick || p.min_z > groundGapAt(call, p)) continue;
    if (surface && std::abs(p.max_z - surface->value) > call.params.number("max_top_gap") + 0.05)
      continue;
    ++s;
  }
  const int m = std::min<int>(s, int(kMaxLegCandidates));
  // A body hangs from a surface through a connected part: the surfaces (the cue's, or
  // every plate) with a connected neighbour.
  std::vector<char> joined(call.scan.parts.size(), 0);
  for (const PartRelation& r : call.scan.relations)
    if (r.connection == Connection::kConnected && r.a >= 0 && r.b >= 0 &&
        r.a < int(joined.size()) && r.b < int(joined.size()))
      joined[r.a] = joined[r.b] = 1;
  int bodies = 0;
  if (surface) {
    for (int id : surface->parts)
      if (id >= 0 && id < int(joined.size()) && joined[id]) bodies = 1;
  } else {
    for (const PrimitivePart& p : call.scan.parts)
      bodies +=
          p.kind == PartKind::kPlate && p.id >= 0 && p.id < int(joined.size()) && joined[p.id];
  }
  double n = 0;
  for (const DesignPattern* p : call.patterns) {
    if (p->realization == "legs") {
      const int count = int(p->params.number("count"));
      const int max_hidden = std::min(int(p->params.number("max_hidden")), count - 2);
      // hidden legs only where fewer are seen (the proposal counts distinct spots)
      for (int hidden = 0; hidden <= (m < count ? std::max(0, max_hidden) : 0); ++hidden)
        n += choose(m, count - hidden);
    }
    if (p->realization == "leg_with_base") n += s;
    if (p->realization == "blob") n += double(call.scan.blobs.size());
    if (p->realization == "body") n += bodies;
  }
  return n;
}

}  // namespace

RecognizerImpl supportToGroundImpl() {
  return {"support_to_ground", proposeSupportToGround, estimateSupportToGround,
          "sticks reaching the ground (for n legs: sets of them), blobs and surfaces with a "
          "connected part (the body below)"};
}

}  // namespace fclass
