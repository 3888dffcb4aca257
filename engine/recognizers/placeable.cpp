// placeable (paper 3.1, 3.2, 4.3.1, fig. 9).
//
// Realizations:
//  - single_plate: every plate (or flat strip, part_geometry.h: a board the segmentation
//    calls a stick for its length) whose deformation is at most max_deformation and at
//    least min_deformation (a surface that must slope or curve: a canopy).
//  - bent_frame: every bent stick (its deformation not limited: bending is what it is).
//  - level_sub_surface: the level sub-surface (level_sub_surface.h) of every deformed stick
//    and of every deformed plate it is not nearly all of (at most kMaxSubSurfaceShare of
//    the plate's points, else single_plate reads the plate): a seat moulded
//    in one shell with its back and arms, or joined by the segmentation to its back or
//    legs. Measured on the sub-surface's points, and its deformation must be at most
//    max_deformation; the hypothesis maps the whole part (its other pieces are not
//    other functional parts).
//  - side_by_side: groups of plates or sticks (`members`) whose directions (plates:
//    normals) are within max_member_angle (parallel by default) that are pairwise
//    chained by gaps ≤ max_gap, with surface height steps ≤ max_height_step between
//    plates of a parallel group (max_member_angle within kParallelTolerance; along the
//    normal), at least min_members of them; each connected group is one hypothesis.
//  - rim_ring: every bent stick running round a centre (rimDisc): the rim of a dish
//    whose well lies on the support within the depth noise, so that the well was taken
//    with the support plane and the rim alone is a part. The surface is the disc the
//    rim's circle bounds (area pi r^2, length and width 2 r, at the rim's mean height).
// Hard tests: length / width at most max_length_to_width (when > 0); the surface does
// not continue level into a larger connected plate (normals within kContinuationAngle,
// heights within kContinuationStep plus two sigma of noise): a piece of a mattress or a
// board the segmentation cut is no surface of its own.
// Measured and graded: area (summed), length and width (the sides of the surface's
// rectangle: a plate's extents 0 and 1, a group's principal extents), height_above_ground
// (centre z), tilt (angle between the surface normal and up), and, when clearance_above
// > 0, the free space above the surface: the box over 80% of its rectangle (less two sigma
// of depth noise at each side) from
// max(1 cm, 3 × roughness) above it up to clearance_above; scan points blocking more
// than max_occupied_fraction of its columns (of the surface) reject the hypothesis,
// unseen samples lower the grade by at most half (free_space.h).
// Cues read: attachment (the surface must be connected to those parts — gap ≤
// max_attachment_gap or an occluded adjacency — and must not use them); support_top
// (every contact point of the support must lie within max_attachment_gap of the surface,
// plus twice the depth noise at the point's range).
// Cues written: supported_surface (parts, centre, upward normal, value = centre height)
// and attachment (parts).
#include "engine/recognizers/placeable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "engine/core/disjoint_sets.h"
#include "engine/parts/circle_fit.h"
#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/connected.h"
#include "engine/relations/free_space.h"
#include "engine/relations/level_sub_surface.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec placeableSpec() {
  ComponentSpec s;
  s.id = "placeable";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a flat surface to place something on: one plate, or plates/sticks side by side";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("area", Dimension::kArea, "visible surface area of the part(s)",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::distribution("length", Dimension::kLength,
                              "longer side of the oriented bounding rectangle",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("width", Dimension::kLength,
                              "shorter side of the oriented bounding rectangle",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("height_above_ground", Dimension::kLength,
                              "height of the surface centre above the support plane",
                              Distribution::uniform(-1e3, 1e3, Dimension::kLength)),
      ParamSpec::distribution("tilt", Dimension::kAngle,
                              "angle between the surface normal and up (0 = horizontal surface, "
                              "90 deg = vertical surface such as a back support)",
                              Distribution::gaussian(0.0, 0.1745, Dimension::kAngle)),
      ParamSpec::number("max_deformation", 0.05, 0.0, 1.0,
                        "largest deformation level (rms distance to the plane / size) allowed"),
      ParamSpec::number("min_deformation", 0.0, 0.0, 1.0,
                        "smallest deformation level a single plate must have (0: any; a cone "
                        "of slope s over a disc has 0.118 tan s)"),
      ParamSpec::quantity("clearance_above", Dimension::kLength, 0.0,
                          "height above the surface that must be free of scan points (0: not "
                          "tested); unseen space counts as unknown, not free"),
      ParamSpec::number("max_occupied_fraction", 0.03, 0.0, 1.0,
                        "largest fraction of the surface over which scan points may stand within "
                        "clearance_above (noise, stray returns) before it counts as covered"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap to the attachment part given as a cue, and to the "
                          "contact points of a support given as a cue"),
      ParamSpec::number("max_length_to_width", 0.0, 0.0, 1e3,
                        "largest ratio of length to width (0: any; a round or square surface "
                        "is 1)"),
  };
  s.realizations = {
      {"single_plate", "one plate, proper or deformed within max_deformation", {}},
      {"bent_frame",
       "one bent stick spanning a surface: a frame bent into a loop or a curved shell the "
       "segmentation calls long along its surface (a bentwood or moulded back)",
       {}},
      {"level_sub_surface",
       "the level, upward-facing piece of one part that is also other surfaces (a moulded "
       "shell's seat, a seat merged with its back)",
       {}},
      {"rim_ring",
       "the level rim of a dish whose well the support plane took: the disc inside it",
       {}},
      {"side_by_side",
       "several parallel plates or sticks side by side forming one surface",
       {ParamSpec::string("members", "any", {"plates", "sticks", "any"},
                          "which primitive parts may form the surface"),
        ParamSpec::integer("min_members", 2, 2, 64, "fewest plates/sticks in the group"),
        ParamSpec::quantity("max_gap", Dimension::kLength, 0.03,
                            "largest gap between neighbouring members"),
        ParamSpec::quantity("max_height_step", Dimension::kLength, 0.02,
                            "largest height difference between parallel members' surfaces"),
        ParamSpec::quantity("max_member_angle", Dimension::kAngle, 15.0 * M_PI / 180.0,
                            "largest angle between neighbouring members' directions (plates: "
                            "normals); above 15 deg the group is of panels meeting at creases (a "
                            "canopy's gores at its ribs), and no height step is asked"),
        ParamSpec::boolean("sheds_outward", false,
                           "every member sloping more than 10 deg leans away from the group's "
                           "centre (a dome's or a cone's panels), not toward it (a shell's "
                           "seat and back)")}},
  };
  s.cues_read = {cues::kSupportTop, cues::kAttachment};
  s.cues_written = {cues::kSupportedSurface, cues::kAttachment};
  s.implemented = true;
  return s;
}

namespace {

/// Largest angle (rad) between members of a parallel side-by-side group, whose surfaces'
/// height steps are tested.
constexpr double kParallelTolerance = 15.0 * M_PI / 180.0;

/// Least slope (rad) of a panel whose lean sheds_outward tests: flatter panels (a dome's
/// top) lean either way within the noise of their normals.
constexpr double kMinPanelSlope = 10.0 * M_PI / 180.0;

/// A sub-surface holding more than this share of its plate's points is the plate itself:
/// single_plate's to read.
constexpr double kMaxSubSurfaceShare = 0.9;
/// Least middle_fill (level_sub_surface.h) of a level sub-surface: a surface carries what
/// is placed on it (a sitter) over its middle, so more than half of the middle must be
/// seen surface; the level rim of a ring or a frame of bars round an opening (a foot
/// ring, a base's rails) holds less.
constexpr double kMinMiddleFill = 0.5;

/// Largest angle (rad) between the normals of a surface and a plate it continues into:
/// the pieces of one board, mattress or cushion the segmentation split meet within a few
/// degrees (a cushion's crown, a mattress's sag: 5 deg); a seat and the back or arm it
/// joins meet at 60-100 deg.
constexpr double kContinuationAngle = 10.0 * M_PI / 180.0;
/// Largest height step (m) between a surface and a plate it continues into, beside two
/// sigma of depth noise: a board's or a mattress's top is one level within 1 cm.
constexpr double kContinuationStep = 0.01;

/// The id of a plate connected to one of `ids` that continues surface `s` level (normals
/// within kContinuationAngle, heights within kContinuationStep plus two sigma of noise)
/// and is larger than it: `s` is then a piece of that plate's surface. -1 when none.
int largerContinuation(const SegmentedScan& scan, const std::vector<int>& ids,
                       const PartSetShape& s) {
  for (const PartRelation& r : scan.relations) {
    if (r.connection != Connection::kConnected) continue;
    const bool a_in = contains(ids, r.a), b_in = contains(ids, r.b);
    if (a_in == b_in) continue;
    const PrimitivePart& q = scan.parts[a_in ? r.b : r.a];
    if (q.kind != PartKind::kPlate || q.area <= s.area) continue;
    if (undirectedAngle(q.direction, s.normal) > kContinuationAngle) continue;
    if (std::abs(q.centroid.z() - s.centroid.z()) >
        kContinuationStep + 2 * scan.noiseAt(s.centroid))
      continue;
    return q.id;
  }
  return -1;
}

/// The graded properties, the clearance and the cues of a surface made of `ids`, or,
/// when `piece` is given, of that piece of them.
Hypothesis gradeSurface(const RecognizerCall& call, std::vector<int> ids,
                        const DesignPattern& pattern, int rank, double prior,
                        const PartSetShape* piece = nullptr) {
  const SegmentedScan& scan = call.scan;
  const ParamSet& P = call.params;
  HypothesisBuilder b(ids, pattern, rank, prior);
  const PartSetShape s = piece ? *piece : describeParts(scan, ids);
  const double gap = P.number("max_attachment_gap");
  if (const Cue* att = call.cues.find(cues::kAttachment)) {
    if (!b.require(!sharesPart(ids, att->parts),
                   "uses a part of the attachment " + idList(att->parts)))
      return b.finish();
    const RelationResult r = connectedSets(scan, ids, att->parts, gap, true);
    b.require(r.holds, "not connected to the attachment " + idList(att->parts) + ": " + r.reason);
  }
  if (const Cue* top = call.cues.find(cues::kSupportTop)) {
    for (const Eigen::Vector3d& q : top->points) {
      // The contact point and the surface are both measured along rays: their distance
      // carries the depth noise of two readings (sqrt(2) sigma); two sigma of range
      // covers it (a seat-to-leg joint read at 3.5 m is ~3 cm off at 1 sigma).
      const double allowed = gap + 2 * scan.noiseAt(q);
      const double d = distanceToParts(scan, q, ids);
      if (!b.require(d <= allowed, "a contact point of the support is " +
                                       formatSi(d, Dimension::kLength) +
                                       " from the surface (at most " +
                                       formatSi(allowed, Dimension::kLength) + ")"))
        break;
    }
  }
  const int larger = largerContinuation(scan, ids, s);
  if (!b.require(larger < 0, "it continues level into the larger plate " + std::to_string(larger) +
                                 ": a piece of that surface"))
    return b.finish();
  double length = s.extents(0), width = s.extents(1);
  if (ids.size() == 1 && !piece) {
    length = scan.parts[ids[0]].extents(0);
    width = scan.parts[ids[0]].extents(1);
  }
  const double max_aspect = P.number("max_length_to_width");
  if (max_aspect > 0) {
    const double aspect = length / std::max(width, 1e-9);
    b.record("length_to_width", aspect);
    b.require(aspect <= max_aspect, "length " + formatSi(length, Dimension::kLength) + " is " +
                                        formatSi(aspect, Dimension::kNone) +
                                        " times the width (at most max_length_to_width " +
                                        formatSi(max_aspect, Dimension::kNone) + ")");
  }
  b.measure("area", s.area, P.distribution("area"));
  b.measure("length", length, P.distribution("length"));
  b.measure("width", width, P.distribution("width"));
  b.measure("height_above_ground", s.centroid.z(), P.distribution("height_above_ground"));
  b.measure("tilt", tiltFromUp(s.normal), P.distribution("tilt"));
  const double clearance = P.number("clearance_above");
  if (b.ok() && clearance > 0) {
    double roughness = 0;
    for (int id : ids) roughness = std::max(roughness, scan.parts[id].roughness);
    const double margin = std::min(std::max(0.01, 3 * roughness), clearance / 2);
    Box box = boxAboveSurface(s, clearance, margin, 0.8);
    // An upright part standing at the surface's edge (a back, a wall) is read up to two
    // sigma of depth noise inside the rectangle: keep the box that far in from each side
    // (never below half its size).
    const double inset = 2 * scan.noiseAt(s.centroid);
    for (int k = 0; k < 2; ++k)
      box.extents[k] = std::max(box.extents[k] - 2 * inset, 0.5 * box.extents[k]);
    const VolumeCensus c = censusBox(scan, call.space, box, std::max(0.005, clearance / 12));
    b.record("clearance_blocked_fraction", c.blockedFraction());
    b.record("clearance_unknown_fraction", c.unknownFraction());
    b.factor("clearance_above", clearanceGrade(c, P.number("max_occupied_fraction")),
             "covered: " + describeCensus(c) + " within " +
                 formatSi(clearance, Dimension::kLength) + " above the surface");
  }
  Cue surface;
  surface.id = cues::kSupportedSurface;
  surface.point = s.centroid;
  surface.direction = s.normal;
  surface.value = s.centroid.z();
  b.addCue(surface);
  Cue att;
  att.id = cues::kAttachment;
  att.point = s.centroid;
  att.direction = s.normal;
  b.addCue(att);
  return b.finish();
}

bool isMember(const PrimitivePart& p, const std::string& members) {
  if (members == "plates") return p.kind == PartKind::kPlate;
  if (members == "sticks") return p.kind == PartKind::kStick;
  return true;
}

/// The first member of `group` (plates) whose surface slopes toward the group's centre:
/// its upward normal tilted at least kMinPanelSlope from up with its horizontal part
/// pointing from the member's centroid toward the group's (the seat and back of a shell
/// lean toward each other), or -1 when every sloping member leans outward (a dome's or a
/// cone's panels shed rain off their edges). Level members pass either way.
int leaningInward(const SegmentedScan& scan, const std::vector<int>& group) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double weight = 0;
  for (int id : group) {
    const PrimitivePart& p = scan.parts[id];
    centre += p.area * p.centroid;
    weight += p.area;
  }
  if (!(weight > 0)) return -1;
  centre /= weight;
  for (int id : group) {
    const PrimitivePart& p = scan.parts[id];
    if (tiltFromUp(p.direction) < kMinPanelSlope) continue;
    Eigen::Vector3d n = p.direction.normalized();
    if (n.z() < 0) n = -n;
    const Eigen::Vector2d out = (p.centroid - centre).head<2>();
    if (n.head<2>().dot(out) < 0) return id;
  }
  return -1;
}

/// A circular rim needs its points round at least this much of its centre (rad): a
/// circle fitted to less than half of one has an unbounded radius, and an arc that short
/// is a bent strip, no ring. A rim seen from 15 deg or more above shows its near half
/// and the inside of its far half.
constexpr double kMinRimCover = M_PI;
/// A rim is a band at most this fraction of its radius wide (10th to 90th percentile of
/// the points' distances from the centre): a dinner plate's rim is about a third of its
/// radius (27 cm plate, 18 cm well); a bent strip's points scatter across the circle.
constexpr double kMaxRimWidth = 0.5;
/// Azimuth bins of the cover test (rad): 10 deg.
constexpr double kRimBin = 10.0 * M_PI / 180.0;

/// The disc bounded by the bent sticks `ids` when they are a rim (see kMinRimCover,
/// kMaxRimWidth): a circle fitted to their points' ground projection (circle_fit.h,
/// object frame), the disc's area pi r^2, its sides 2 r, its centre the circle's (at the
/// points' mean height) and its normal that of their least-squares plane, upward (a
/// tilted rim grades by its tilt). Empty with `why` set when they are no rim.
std::optional<PartSetShape> rimDisc(const SegmentedScan& scan, const std::vector<int>& ids,
                                    std::string* why) {
  std::vector<int> idx;
  for (int id : ids)
    idx.insert(idx.end(), scan.parts[id].point_indices.begin(), scan.parts[id].point_indices.end());
  std::vector<Eigen::Vector3d> pts;
  for (int i : idx) pts.push_back(scan.points[i]);
  // In the ground plane: a rim resting on the support is level, and its least-squares
  // plane tilts toward its seen near side, whose outer slope rises. Algebraic: an oval
  // dish's centre stays inside its rim (circle_fit.h).
  const Circle3d circle = fitCircleAlgebraic(pts, Eigen::Vector3d::UnitZ());
  if (!circle.valid || !(circle.radius > 0)) {
    *why = "its points fit no circle";
    return std::nullopt;
  }
  // Distances from the centre and azimuths round it, in the circle's plane.
  const Eigen::Vector3d n = circle.normal.normalized();
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<double> dist;
  std::vector<char> bins(int(std::ceil(2 * M_PI / kRimBin)), 0);
  for (const Eigen::Vector3d& q : pts) {
    const Eigen::Vector3d d = q - circle.center;
    const Eigen::Vector2d in_plane(d.dot(e1), d.dot(e2));
    dist.push_back(in_plane.norm());
    const int bin = int((std::atan2(in_plane.y(), in_plane.x()) + M_PI) / kRimBin);
    bins[std::clamp(bin, 0, int(bins.size()) - 1)] = 1;
  }
  const double cover = kRimBin * std::count(bins.begin(), bins.end(), 1);
  std::sort(dist.begin(), dist.end());
  const double width = dist[dist.size() * 9 / 10] - dist[dist.size() / 10];
  if (cover < kMinRimCover) {
    *why = "it runs round only " + formatSi(cover, Dimension::kAngle) +
           " of its circle's centre (a rim at least " + formatSi(kMinRimCover, Dimension::kAngle) +
           ")";
    return std::nullopt;
  }
  if (width > kMaxRimWidth * circle.radius) {
    *why = "a band " + formatSi(width, Dimension::kLength) + " wide round a circle of radius " +
           formatSi(circle.radius, Dimension::kLength) + " (a rim at most " +
           formatSi(kMaxRimWidth, Dimension::kNone) + " of it)";
    return std::nullopt;
  }
  PartSetShape s = describePoints(scan, idx, M_PI * circle.radius * circle.radius);
  s.centroid = s.box_center = circle.center;
  s.direction = s.normal;  // the points' plane (upward): a rim not lying level is graded so
  s.axes.col(0) = e1;
  s.axes.col(1) = e2;
  s.axes.col(2) = n;
  s.extents = Eigen::Vector3d(2 * circle.radius, 2 * circle.radius, s.max_z - s.min_z);
  return s;
}

std::vector<Hypothesis> proposePlaceable(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  const double max_def = call.params.number("max_deformation");
  const double min_def = call.params.number("min_deformation");
  std::vector<Hypothesis> out;
  forPatterns(call, "single_plate", [&](const DesignPattern& pat, int rank, double prior) {
    for (const PrimitivePart& p : scan.parts) {
      if (p.kind != PartKind::kPlate && !isFlatStrip(p)) continue;
      if (p.deformation > max_def || p.deformation < min_def) {
        HypothesisBuilder b({p.id}, pat, rank, prior);
        b.record("deformation", p.deformation);
        b.require(false,
                  "deformation " + formatSi(p.deformation, Dimension::kNone) +
                      (p.deformation > max_def
                           ? " above max_deformation " + formatSi(max_def, Dimension::kNone)
                           : " below min_deformation " + formatSi(min_def, Dimension::kNone)));
        out.push_back(b.finish());
        continue;
      }
      Hypothesis h = gradeSurface(call, {p.id}, pat, rank, prior);
      h.measurements["deformation"] = p.deformation;
      out.push_back(std::move(h));
    }
  });
  forPatterns(call, "bent_frame", [&](const DesignPattern& pat, int rank, double prior) {
    for (const PrimitivePart& p : scan.parts) {
      if (p.kind != PartKind::kStick || !p.deformed) continue;
      Hypothesis h = gradeSurface(call, {p.id}, pat, rank, prior);
      h.measurements["deformation"] = p.deformation;
      out.push_back(std::move(h));
    }
  });
  forPatterns(call, "rim_ring", [&](const DesignPattern& pat, int rank, double prior) {
    std::vector<int> pieces;
    for (const PrimitivePart& p : scan.parts)
      if (p.kind == PartKind::kStick && p.deformed) pieces.push_back(p.id);
    std::vector<char> whole(scan.parts.size(), 0);  // a rim by itself
    const auto propose = [&](const std::vector<int>& ids, bool report) {
      std::string why;
      const std::optional<PartSetShape> disc = rimDisc(scan, ids, &why);
      if (disc) {
        out.push_back(gradeSurface(call, ids, pat, rank, prior, &*disc));
        return true;
      }
      if (report) {
        HypothesisBuilder b(ids, pat, rank, prior);
        b.require(false, "no rim: " + why);
        out.push_back(b.finish());
      }
      return false;
    };
    for (int id : pieces) whole[id] = propose({id}, true);
    // A rim the segmentation cut in two (where the view grazes it, or at a noisy seam):
    // two bent sticks that touch (max_attachment_gap), neither a rim by itself. A box
    // test per pair before the point-to-point gap, as side_by_side's.
    const double gap = call.params.number("max_attachment_gap");
    std::vector<Eigen::AlignedBox3d> bounds;
    for (int id : pieces) bounds.push_back(partsBounds(scan, {id}));
    for (size_t i = 0; i < pieces.size(); ++i)
      for (size_t j = i + 1; j < pieces.size(); ++j)
        if (!whole[pieces[i]] && !whole[pieces[j]] && boundsGap(bounds[i], bounds[j]) <= gap &&
            partGap(scan, pieces[i], pieces[j]) <= gap)
          propose({pieces[i], pieces[j]}, false);
  });
  forPatterns(call, "level_sub_surface", [&](const DesignPattern& pat, int rank, double prior) {
    const Distribution& area = call.params.distribution("area");
    const Distribution& height = call.params.distribution("height_above_ground");
    for (const PrimitivePart& p : scan.parts) {
      // A proper part is planar: its level piece is all of it or a sliver. A piece has at
      // most its part's area and lies within its heights: parts that cannot hold a
      // surface of the graded area at a graded height are not binned.
      if (!p.deformed || p.area < area.lower() || p.max_z < height.lower() ||
          p.min_z > height.upper())
        continue;
      const LevelSubSurface sub = levelSubSurface(scan, p.id);
      if (!sub.found) continue;
      const double share = sub.share;
      // A plate that is nearly all level is single_plate's to read; a deformed stick (a
      // cushion the segmentation calls long by its curved length) is read here whole.
      if (p.kind == PartKind::kPlate && share > kMaxSubSurfaceShare) continue;
      if (sub.deformation > max_def || sub.middle_fill < kMinMiddleFill) {
        HypothesisBuilder b({p.id}, pat, rank, prior);
        b.record("deformation", sub.deformation);
        b.record("middle_fill", sub.middle_fill);
        char fill[128];
        std::snprintf(fill, sizeof fill,
                      "its level piece fills %.0f%% of its middle (a rim round an opening; at "
                      "least %.0f%%)",
                      100 * sub.middle_fill, 100 * kMinMiddleFill);
        b.require(false, sub.deformation > max_def
                             ? "its level piece's deformation " +
                                   formatSi(sub.deformation, Dimension::kNone) +
                                   " above max_deformation " + formatSi(max_def, Dimension::kNone)
                             : std::string(fill));
        out.push_back(b.finish());
        continue;
      }
      // The level piece continuing level into a plate beside it (a round seat the
      // segmentation cut across, its front a plate, its rear joined to the back) is one
      // surface with that plate: the two together are graded.
      std::vector<int> ids = {p.id};
      PartSetShape shape = sub.shape;
      const int joined = largerContinuation(scan, {p.id}, sub.shape);
      if (joined >= 0) {
        std::vector<int> points = sub.points;
        const PrimitivePart& q = scan.parts[joined];
        points.insert(points.end(), q.point_indices.begin(), q.point_indices.end());
        shape = describePoints(scan, points, sub.area + q.area);
        ids = {std::min(p.id, q.id), std::max(p.id, q.id)};
      }
      Hypothesis h = gradeSurface(call, ids, pat, rank, prior, &shape);
      h.measurements["deformation"] = sub.deformation;
      h.measurements["sub_surface_share"] = share;
      out.push_back(std::move(h));
    }
  });
  forPatterns(call, "side_by_side", [&](const DesignPattern& pat, int rank, double prior) {
    const std::string members = pat.params.text("members");
    const int min_members = int(pat.params.number("min_members"));
    const double max_gap = pat.params.number("max_gap");
    const double max_step = pat.params.number("max_height_step");
    const double max_angle = pat.params.number("max_member_angle");
    const bool sheds_outward = pat.params.boolean("sheds_outward");
    std::vector<int> cand;
    for (const PrimitivePart& p : scan.parts)
      if (isMember(p, members) && p.deformation <= max_def) cand.push_back(p.id);
    DisjointSets sets(scan.parts.size());  // neighbouring parallel members
    // Members whose bounds are farther apart than max_gap are not neighbours: one box
    // test per pair before the point-to-point gap (clutter brings many parallel sticks).
    std::vector<Eigen::AlignedBox3d> bounds;
    for (int id : cand) bounds.push_back(partsBounds(scan, {id}));
    for (size_t i = 0; i < cand.size(); ++i)
      for (size_t j = i + 1; j < cand.size(); ++j) {
        const PrimitivePart& a = scan.parts[cand[i]];
        const PrimitivePart& c = scan.parts[cand[j]];
        if (a.kind != c.kind) continue;
        const double angle = undirectedAngle(a.direction, c.direction);
        if (angle > max_angle) continue;
        if (a.kind == PartKind::kPlate && max_angle <= kParallelTolerance &&
            std::abs((c.centroid - a.centroid).dot(a.direction)) > max_step)
          continue;
        if (boundsGap(bounds[i], bounds[j]) > max_gap || partGap(scan, a.id, c.id) > max_gap)
          continue;
        sets.unite(a.id, c.id);
      }
    std::map<int, std::vector<int>> groups;
    for (int id : cand) groups[sets.find(id)].push_back(id);
    for (auto& [r, g] : groups) {
      if (int(g.size()) < min_members) continue;
      const int inward = sheds_outward ? leaningInward(scan, g) : -1;
      if (inward >= 0) {
        HypothesisBuilder b(g, pat, rank, prior);
        b.require(false, "panel " + std::to_string(inward) +
                             " leans toward the surface's centre: a bowl or a shell, not a "
                             "surface sloping off its edges");
        out.push_back(b.finish());
        continue;
      }
      out.push_back(gradeSurface(call, g, pat, rank, prior));
    }
  });
  return finishHypotheses(std::move(out));
}

/// Plates (single_plate), deformed parts (level_sub_surface, rim_ring) plus members / 2
/// (side_by_side); with
/// an attachment cue only parts recorded as adjacent to the attachment count.
double estimatePlaceable(const RecognizerCall& call) {
  const Cue* att = call.cues.find(cues::kAttachment);
  std::vector<char> near(call.scan.parts.size(), att == nullptr);
  if (att)
    for (const PartRelation& r : call.scan.relations) {
      if (contains(att->parts, r.a)) near[r.b] = 1;
      if (contains(att->parts, r.b)) near[r.a] = 1;
    }
  double plates = 0, all = 0, deformed = 0;
  for (const PrimitivePart& p : call.scan.parts) {
    if (!near[p.id]) continue;
    all += 1;
    deformed += p.deformed ? 1 : 0;
    plates += p.kind == PartKind::kPlate || isFlatStrip(p) ? 1 : 0;
  }
  double n = 0;
  if (usesRealization(call, "single_plate")) n += plates;
  if (usesRealization(call, "level_sub_surface")) n += deformed;
  if (usesRealization(call, "rim_ring")) n += deformed;
  if (usesRealization(call, "side_by_side")) n += all / 2;
  return n;
}

}  // namespace

RecognizerImpl placeableImpl() {
  return {"placeable", proposePlaceable, estimatePlaceable, "plates, and parts side by side"};
}

}  // namespace fclass
