// handle (paper 4.3.1: "the number of sides (one or two), the direction of handle, the
// connected part, and the graspability dimensions").
//
// The attachment (the part the handle is on): the parts of the attachment cue; without
// it, the largest part (by area) that the candidate touches (connected, occluded, or
// within max_attachment_gap) and that is larger than the candidate. When one of the
// attachment's parts is fitted by a cylinder or cone, distances to the attachment are
// radial distances to that surface (positive outside) between its ends and distances to
// its end discs past them; otherwise distances to its points. Unless attach_at_ends, a
// handle whose contacts lie on a cylinder's end disc (continuing its axis) is rejected.
//
// A candidate H is every other part, and every chain of two or three connected parts
// off the attachment (a loop the segmentation cut into pieces at its bends), fitted as
// one part (fitPart on their points). For every candidate H (stick or plate), with u
// its principal axis and t the position
// of its points along u: the points within max_attachment_gap of the attachment are its
// contacts; the quarters of H at either end of u are its ends.
//  - two_sided: both ends have contacts; one_sided: exactly one end has contacts.
//  - An end of a two-sided candidate without contacts is attached out of sight (a loop
//    seen across its grip hides its root behind it) when its point nearest the
//    attachment lies within max_attachment_gap plus the grip's thickness of it, the path
//    from there to the surface leaves the grip's axis sideways, and no sample of that path
//    was seen free; the share of the path the sensor did not see lowers the grade by at
//    most half (hidden_root).
//  - The middle half of H must not lie on the attachment (fewer than half of its points
//    are closer than kOnAttachment × max_attachment_gap), and H must be smaller than
//    the attachment.
// Measured and graded: offset (largest distance of H from the attachment), grasp_length
// (two_sided: the distance between the mean contact points of the two ends; one_sided:
// H's length), grasp_thickness (sticks: their diameter; plates: area / centre-line
// length).
// Free space for the fingers, tested against the scan (free_space.h):
//  - two_sided: the opening between the grip and the attachment must be at least
//    finger_clearance wide (offset − grasp_thickness), and the box filling it (the middle
//    half of the span, the part's width across, a margin of max(2 mm, 2 × roughness) from
//    both surfaces) may be blocked by scan points over at most max_occupied_fraction of
//    its cross-section (columns along the direction the fingers pass through).
//  - one_sided: the shell from the bar's surface out to finger_clearance around its
//    distal half, tested the same way.
//  Blocked space rejects; space the sensor did not see lowers the grade by at most half.
//  With a space oracle, at least min_free_fraction of the finger space must have been
//  seen free (evidence that there is an opening at all, not just unseen space behind a
//  surface).
// Cue read: attachment. Cues written: none.
#include "engine/recognizers/handle.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "engine/parts/part_fitting.h"
#include "engine/parts/point_grid.h"
#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/free_space.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec handleSpec() {
  ComponentSpec s;
  s.id = "handle";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a graspable part attached on one or two sides to the object";
  s.cost = 1.5;
  s.params = {
      ParamSpec::distribution("grasp_length", Dimension::kLength,
                              "length of the graspable span: between the two attachment points "
                              "(two-sided), the part's length (one-sided)",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::distribution("grasp_thickness", Dimension::kLength,
                              "thickness of the handle where it is held",
                              Distribution::uniform(0.0, 0.2, Dimension::kLength)),
      ParamSpec::distribution("offset", Dimension::kLength,
                              "largest distance of the handle from the attachment's surface",
                              Distribution::uniform(0.0, 1.0, Dimension::kLength)),
      ParamSpec::quantity("finger_clearance", Dimension::kLength, 0.015,
                          "free space needed between handle and attachment for fingers; scan "
                          "points there make it ungraspable, unseen space is unknown"),
      ParamSpec::number("max_occupied_fraction", 0.05, 0.0, 1.0,
                        "largest fraction of the finger space's cross-section that scan points "
                        "may block (stray returns at the handle's edges) before it is blocked"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.02,
                          "largest gap between a handle end and the attachment"),
      ParamSpec::boolean("attach_at_ends", false,
                         "the handle may attach to a cylindrical part's end, continuing its "
                         "axis (handles at both ends of a roller); off, it must attach to "
                         "the side (a stem under a bowl is no handle)"),
      ParamSpec::number("min_free_fraction", 0.1, 0.0, 1.0,
                        "with a space oracle, the smallest fraction of the finger space the "
                        "sensor must have seen free: some evidence of an opening (0: none "
                        "needed); without an oracle nothing is seen and this is not tested"),
  };
  s.realizations = {
      {"two_sided", "a loop connected to the attachment at both ends", {}},
      {"one_sided", "a bar connected to the attachment at one end", {}},
  };
  s.cues_read = {cues::kAttachment};
  s.implemented = true;
  return s;
}

namespace {

/// Most points of a candidate used for its measurements (evenly strided).
constexpr size_t kMaxHandlePoints = 500;
/// A point of the handle's middle lies on the attachment when it is closer than this
/// fraction of max_attachment_gap.
constexpr double kOnAttachment = 0.25;

/// Cells of the attachment's grid (max_attachment_gap wide) within which its nearest
/// point is found exactly: contacts (one gap), hidden roots (a gap and a grip's
/// thickness) and the offsets of small handles (a few centimetres).
constexpr double kExactNearestCells = 4;

struct Attachment {
  std::vector<int> parts;
  double area = 0;
  bool cylinder = false;
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  double radius = 0;
  /// m, the cylinder part's extent along `axis` (from `c`): it ends there.
  double axial_min = 0, axial_max = 0;
  /// The parts' points, for exact nearest points (a strided sample of a large body
  /// misses the small piece of it a handle's end stands on: a strap's foot).
  std::shared_ptr<const PointGrid> grid;

  /// The attachment's point nearest q: exact within kExactNearestCells grid cells of q
  /// (where contacts and clearances are decided), the nearest of a strided sample beyond.
  /// q itself when the parts have no points.
  Eigen::Vector3d nearest(const SegmentedScan& scan, const Eigen::Vector3d& q) const {
    const Eigen::Vector3d sampled = closestPointOfParts(scan, q, parts, 300);
    if (!grid) return sampled;
    double best = (sampled - q).squaredNorm();
    int best_i = -1;
    const double radius = std::min(std::sqrt(best), kExactNearestCells * grid->cell());
    grid->forEachPointWithin(q, radius, [&](int i) {
      const double d2 = (scan.points[i] - q).squaredNorm();
      if (d2 < best || (d2 == best && (best_i < 0 || i < best_i))) best = d2, best_i = i;
    });
    return best_i >= 0 ? scan.points[best_i] : sampled;
  }

  /// Signed distance of q to the attachment's surface (m; cylinder: positive outside;
  /// beyond the cylinder's ends the distance to its end disc — a handle continuing a
  /// roller's axis is not on the roller).
  double distance(const SegmentedScan& scan, const Eigen::Vector3d& q) const {
    if (cylinder) {
      const Eigen::Vector3d d = q - c;
      const double s = d.dot(axis);
      const double radial = (d - s * axis).norm() - radius;
      const double beyond = std::max({0.0, axial_min - s, s - axial_max});
      if (beyond <= 0) return radial;
      return std::hypot(beyond, std::max(0.0, radial));
    }
    return (nearest(scan, q) - q).norm();
  }
  /// Whether q lies past one of a cylinder's ends by more than half of `gap` (m), within
  /// its radius of the axis: on the end disc's side, not on the side surface.
  bool onEnd(const Eigen::Vector3d& q, double gap) const {
    if (!cylinder) return false;
    const Eigen::Vector3d d = q - c;
    const double s = d.dot(axis);
    const double beyond = std::max({0.0, axial_min - s, s - axial_max});
    return beyond > 0.5 * gap && (d - s * axis).norm() < radius;
  }
  /// Unit direction from the attachment's surface toward q.
  Eigen::Vector3d outward(const SegmentedScan& scan, const Eigen::Vector3d& q) const {
    Eigen::Vector3d d;
    if (cylinder) {
      d = q - c;
      d -= d.dot(axis) * axis;
    } else {
      d = q - closestPointOfParts(scan, q, parts, 300);
    }
    return d.norm() > 1e-9 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
  }
};

/// The attachment made of `parts`; its grid's cells are `cell` (m) wide.
Attachment makeAttachment(const SegmentedScan& scan, const std::vector<int>& parts, double cell) {
  Attachment a;
  a.parts = parts;
  std::vector<int> idx;
  for (int id : parts)
    idx.insert(idx.end(), scan.parts.at(id).point_indices.begin(),
               scan.parts.at(id).point_indices.end());
  if (!idx.empty() && cell > 0) a.grid = std::make_shared<PointGrid>(scan.points, idx, cell);
  double best = -1;
  for (int id : parts) {
    const PrimitivePart& p = scan.parts.at(id);
    a.area += p.area;
    const bool cyl =
        p.quadric.type == QuadricType::kCylinder || p.quadric.type == QuadricType::kCone;
    if (cyl && p.quadric.radius > 0 && p.area > best) {
      best = p.area;
      a.cylinder = true;
      a.c = p.quadric.center;
      a.axis = p.quadric.axis.normalized();
      a.radius = p.quadric.radius;
      a.axial_min = INFINITY, a.axial_max = -INFINITY;
      for (int i : p.point_indices) {
        const double s = (scan.points[i] - a.c).dot(a.axis);
        a.axial_min = std::min(a.axial_min, s), a.axial_max = std::max(a.axial_max, s);
      }
    }
  }
  return a;
}

/// The largest touching part larger than `h`, or -1.
int findAttachment(const RecognizerCall& call, const PrimitivePart& h, double gap) {
  int best = -1;
  for (const PrimitivePart& p : call.scan.parts) {
    if (p.id == h.id || p.area <= h.area) continue;
    const Connection conn = partConnection(call.scan, h.id, p.id);
    const bool touching = conn == Connection::kConnected || conn == Connection::kOccluded ||
                          partGap(call.scan, h.id, p.id) <= gap;
    if (touching && (best < 0 || p.area > call.scan.parts[best].area)) best = p.id;
  }
  return best;
}

/// Samples along the path from a handle's end to the attachment's surface, every this
/// many metres (a few per centimetre of a hidden root).
constexpr double kRootPathStep = 0.002;

/// A hidden root leaves the grip sideways: its path runs at least 45 deg off the grip's
/// axis (cosine at most this); a path along the axis runs back through the handle itself
/// (an arm standing out from the body), whose inside is never seen either.
constexpr double kMaxRootAlongAxis = 0.7071;

/// An end of a handle whose root may be hidden from the sensor.
struct HiddenRoot {
  bool hidden = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< the end's point nearest the surface
  double unseen_fraction = 0;  ///< of the path's samples, those the sensor could not see
  std::string why;             ///< when not hidden: what the scan shows instead
};

/// How the way from a grip's end to the surface may run where its root is hidden.
enum class RootWay {
  /// sideways off the grip's axis (kMaxRootAlongAxis): a loop's arm behind its end; a
  /// way along the axis would run through the grip itself
  kSideways,
  /// any way on the end's side of the grip's centre, sideways or onward (a bar on a
  /// part's end, the joint behind the part's rim as the view has it), not back along the
  /// grip past its centre
  kNotBack,
};

/// The end of `pts` (those `in_end` accepts; `d`: their distances to `att`) whose point
/// nearest the attachment lies within `reach` (m) of it, with no sample of the straight
/// path from that point to the surface (its ends' kRootPathStep excluded) seen free, and
/// the path running as `way` asks (`u`: the grip's axis, `centre` its centre): the root
/// may run there out of sight. Without a space oracle nothing is seen free.
HiddenRoot hiddenRoot(const SegmentedScan& scan, const SpaceOracle* space, const Attachment& att,
                      const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& d,
                      const std::function<bool(size_t)>& in_end, double reach,
                      const Eigen::Vector3d& u, const Eigen::Vector3d& centre, RootWay way,
                      const std::string& end) {
  HiddenRoot out;
  size_t best = pts.size();
  for (size_t i = 0; i < pts.size(); ++i)
    if (in_end(i) && (best == pts.size() || d[i] < d[best])) best = i;
  if (best == pts.size()) return out;
  if (d[best] > reach) {
    out.why = end + " stands " + formatSi(d[best], Dimension::kLength) +
              " off it (a hidden root reaches " + formatSi(reach, Dimension::kLength) + ")";
    return out;
  }
  const Eigen::Vector3d q = pts[best];
  const Eigen::Vector3d outward = att.outward(scan, q);
  const Eigen::Vector3d foot = q - outward * d[best];
  if (way == RootWay::kSideways && std::abs(outward.dot(u)) > kMaxRootAlongAxis) {
    out.why = end + "'s way to it runs along the handle's axis, through the handle";
    return out;
  }
  if (way == RootWay::kNotBack && (q - centre).dot(u) * (foot - centre).dot(u) <= 0) {
    out.why = end + "'s way to it runs back along the grip past its centre";
    return out;
  }
  const int samples = static_cast<int>((q - foot).norm() / kRootPathStep) - 1;
  int unseen = 0;
  for (int k = 1; k <= samples; ++k) {
    const Eigen::Vector3d s = q + (foot - q) * (static_cast<double>(k) / (samples + 1));
    const SpaceState state = space ? space->query(s) : SpaceState::kUnknown;
    if (state == SpaceState::kFree) {
      out.why = "free space is seen between " + end + " and it";
      return out;
    }
    unseen += state == SpaceState::kUnknown ? 1 : 0;
  }
  out.hidden = true;
  out.point = q;
  out.unseen_fraction = samples > 0 ? static_cast<double>(unseen) / samples : 0.0;
  return out;
}

/// Grades candidate `h` (one part, or pieces fitted as one: `ids`, sorted).
Hypothesis gradeHandle(const RecognizerCall& call, const PrimitivePart& h,
                       const std::vector<int>& ids, const Attachment& att, const DesignPattern& pat,
                       int rank, double prior) {
  const SegmentedScan& scan = call.scan;
  const ParamSet& P = call.params;
  const bool two = pat.realization == "two_sided";
  HypothesisBuilder b(ids, pat, rank, prior);
  b.record("attachment_part", att.parts.empty() ? -1 : att.parts.front());
  if (!b.require(h.area < att.area, "not smaller than the part it is attached to"))
    return b.finish();
  const double gap = P.number("max_attachment_gap");
  const Eigen::Vector3d u = h.axes.col(0);
  const size_t stride = std::max<size_t>(1, h.point_indices.size() / kMaxHandlePoints);
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> t, d;
  for (size_t k = 0; k < h.point_indices.size(); k += stride) {
    const Eigen::Vector3d& q = scan.points[h.point_indices[k]];
    pts.push_back(q);
    t.push_back((q - h.centroid).dot(u));
    d.push_back(att.distance(scan, q));
  }
  if (!b.require(!pts.empty(), "no points")) return b.finish();
  const double tmin = *std::min_element(t.begin(), t.end());
  const double tmax = *std::max_element(t.begin(), t.end());
  const double L = tmax - tmin;
  Eigen::Vector3d c1 = Eigen::Vector3d::Zero(), c2 = Eigen::Vector3d::Zero();
  int n1 = 0, n2 = 0, mid = 0, mid_contacts = 0;
  size_t far = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (d[i] > d[far]) far = i;
    const bool contact = d[i] <= gap;
    if (t[i] <= tmin + 0.25 * L) {
      if (contact) c1 += pts[i], ++n1;
    } else if (t[i] >= tmax - 0.25 * L) {
      if (contact) c2 += pts[i], ++n2;
    } else {
      ++mid;
      mid_contacts += d[i] <= kOnAttachment * gap ? 1 : 0;
    }
  }
  double thickness = h.thickness;
  if (h.kind == PartKind::kPlate) {
    const double centre_line =
        std::max(h.extents(0), std::sqrt(std::max(h.elongation, 1.0) * h.area));
    thickness = centre_line > 0 ? h.area / centre_line : h.extents(1);
  }
  b.record("end_contacts", double((n1 > 0) + (n2 > 0)));
  // The end at `low_end` (else the high end) taken as attached where its root may run
  // hidden (hiddenRoot, the way running as `way` asks); when it may not, the reason is
  // appended to `*failure`.
  auto attachHiddenRoot = [&](bool low_end, RootWay way, const std::string& end,
                              const std::string& unseen, std::string* failure) {
    const HiddenRoot root = hiddenRoot(
        scan, call.space, att, pts, d,
        [&](size_t i) { return low_end ? t[i] <= tmin + 0.25 * L : t[i] >= tmax - 0.25 * L; },
        gap + thickness, u, h.centroid, way, end);
    b.record("hidden_root", root.hidden ? 1.0 : 0.0);
    if (root.hidden) {
      (low_end ? c1 : c2) = root.point;
      (low_end ? n1 : n2) = 1;
      b.factor("hidden_root", 1.0 - 0.5 * root.unseen_fraction, unseen);
    } else if (!root.why.empty()) {
      *failure += ": " + root.why;
    }
  };
  // A bar on a part's far end, the part in front of the joint, shows its end standing
  // off the part by the hidden length of its root; as for a loop's end below, up to the
  // grip's thickness more than the gap, and no seen-free space between.
  std::string no_end = "no end within max_attachment_gap of the attachment";
  if (!two && n1 == 0 && n2 == 0) {
    const size_t near = std::min_element(d.begin(), d.end()) - d.begin();
    attachHiddenRoot(t[near] <= tmin + 0.5 * L, RootWay::kNotBack, "its nearer end",
                     "the root of its end is not seen", &no_end);
  }
  if (!b.require(n1 > 0 || n2 > 0, no_end)) return b.finish();
  // A loop seen across its grip, in front of what it is on, hides the root of an end
  // behind that end: the end's seen face stands off the surface by up to the grip's
  // thickness more than the gap, and no seen-free space separates it from the surface.
  std::string one_end = "attached at one end only";
  if (two && (n1 == 0) != (n2 == 0))
    attachHiddenRoot(n1 == 0, RootWay::kSideways, "the other end", "the root of an end is not seen",
                     &one_end);
  if (two && !b.require(n1 > 0 && n2 > 0, one_end)) return b.finish();
  if (!two && !b.require(!(n1 > 0 && n2 > 0), "attached at both ends")) return b.finish();
  if (!b.require(mid == 0 || mid_contacts * 2 < mid, "its middle lies on the attachment"))
    return b.finish();
  // A bar continuing a cylinder's axis past its end (a roller's handle; a stem under a
  // bowl) is attached to its end disc, not to its side.
  if (att.cylinder && !P.boolean("attach_at_ends")) {
    const Eigen::Vector3d contact = n1 > 0 ? Eigen::Vector3d(c1 / n1) : Eigen::Vector3d(c2 / n2);
    if (!b.require(!att.onEnd(contact, gap),
                   "attached to the end of the part, along its axis (attach_at_ends is off)"))
      return b.finish();
  }
  const double offset = d[far];
  double span = h.length;
  if (two) span = (c1 / n1 - c2 / n2).norm();
  b.measure("offset", offset, P.distribution("offset"));
  b.measure("grasp_length", span, P.distribution("grasp_length"));
  b.measure("grasp_thickness", thickness, P.distribution("grasp_thickness"));
  if (!b.ok()) return b.finish();
  const double clearance = P.number("finger_clearance");
  const double margin = std::max(0.002, 2 * h.roughness);
  VolumeCensus census;
  if (two) {
    const double inner = offset - thickness;
    b.record("opening", inner);
    if (!b.require(inner >= clearance, "the opening between the handle and the part is " +
                                           formatSi(inner, Dimension::kLength) +
                                           " (fingers need finger_clearance " +
                                           formatSi(clearance, Dimension::kLength) + ")"))
      return b.finish();
    const Eigen::Vector3d m = pts[far];
    const Eigen::Vector3d w = att.outward(scan, m);
    Eigen::Vector3d along = u - u.dot(w) * w;
    along = along.norm() > 1e-9 ? Eigen::Vector3d(along.normalized()) : w.unitOrthogonal();
    const Eigen::Vector3d across = w.cross(along);
    double wmin = std::numeric_limits<double>::infinity(), wmax = -wmin;
    for (const Eigen::Vector3d& q : pts) {
      wmin = std::min(wmin, (q - m).dot(across));
      wmax = std::max(wmax, (q - m).dot(across));
    }
    Box box;
    box.axes.col(0) = w;
    box.axes.col(1) = along;
    box.axes.col(2) = across;
    box.extents = Eigen::Vector3d(std::max(inner - 2 * margin, 1e-3), std::max(0.5 * span, 1e-3),
                                  std::max(wmax - wmin, 0.005));
    const Eigen::Vector3d surface_point = m - w * offset;
    // centred between the two attachment points along the handle
    const Eigen::Vector3d between = (c1 / n1 + c2 / n2) / 2;
    box.center = surface_point + w * (inner / 2) + across * ((wmin + wmax) / 2) +
                 along * (between - m).dot(along);
    census = censusBox(scan, call.space, box, std::max(0.0015, std::min(clearance, inner) / 6));
  } else {
    // the distal half: from the centre to the end without contacts, round the grip's
    // axis. A single view sees the grip's near half, whose points' centroid lies in front
    // of the axis (2/pi of a radius for a cylinder); round the centroid the grip's own
    // sides would stand in the finger space. The axis lies a radius behind the grip's
    // front (its 5th percentile toward the sensor, against stray points).
    Eigen::Vector3d away = h.centroid - scan.sensor_origin;
    away -= away.dot(u) * u;
    Eigen::Vector3d to_axis = Eigen::Vector3d::Zero();
    if (away.norm() > 1e-9 && !pts.empty()) {
      away.normalize();
      std::vector<double> depth;
      for (const Eigen::Vector3d& q : pts) depth.push_back((q - h.centroid).dot(away));
      std::nth_element(depth.begin(), depth.begin() + depth.size() / 20, depth.end());
      const double front = depth[depth.size() / 20];  // <= 0: in front of the centroid
      to_axis = away * std::clamp(thickness / 2 + front, 0.0, thickness / 2);
    }
    const Eigen::Vector3d a = h.centroid + to_axis;
    const Eigen::Vector3d e = a + u * (n1 > 0 ? tmax : tmin);
    const double len = (e - a).norm();
    const double r_in = thickness / 2 + margin, r_out = thickness / 2 + clearance;
    Box box;
    box.axes.col(0) = (e - a).norm() > 1e-9 ? Eigen::Vector3d((e - a).normalized()) : u;
    box.axes.col(1) = box.axes.col(0).unitOrthogonal();
    box.axes.col(2) = box.axes.col(0).cross(box.axes.col(1));
    box.extents = Eigen::Vector3d(std::max(len, 1e-3), 2 * r_out, 2 * r_out);
    box.center = (a + e) / 2;
    census = censusBox(scan, call.space, box, std::max(0.0015, clearance / 5),
                       [&](const Eigen::Vector3d& q) {
                         const double r = std::hypot(q.y(), q.z());
                         return r >= r_in && r <= r_out;
                       });
  }
  b.record("finger_space_blocked_fraction", census.blockedFraction());
  b.record("finger_space_unknown_fraction", census.unknownFraction());
  b.record("finger_space_free_fraction", census.freeFraction());
  if (call.space && census.samples > 0 &&
      !b.require(census.freeFraction() >= P.number("min_free_fraction"),
                 "no opening seen for the fingers: " + describeCensus(census)))
    return b.finish();
  b.factor("finger_clearance", clearanceGrade(census, P.number("max_occupied_fraction")),
           "no room for fingers: " + describeCensus(census));
  return b.finish();
}

/// Most pieces one handle is joined from: a loop cut at its two bends is three.
constexpr size_t kMaxHandlePieces = 3;
/// A piece of a handle is a small appendage of what it is on: at most this share of the
/// attachment's area (a cup's handle pieces are about a tenth of its body's).
constexpr double kMaxPieceAreaFraction = 0.25;

/// The chains of 2..kMaxHandlePieces parts that start at `first`, each next part
/// connected (or occluded) with the one before, none of them in `att`, larger than
/// kMaxPieceAreaFraction of it, or longer than `max_piece` (m), and whose two end parts
/// both touch the attachment — adjacent to it, or within `gap` (m, max_attachment_gap,
/// the distance a handle's contacts may have from it anyway), as a grip on a roller's end
/// disc where no boundary between them was recorded — (a loop from the body back to it,
/// or a grip the segmentation split along its length); sorted part ids, each chain once.
std::vector<std::vector<int>> pieceChains(const SegmentedScan& scan, int first,
                                          const Attachment& att, double max_piece, double gap) {
  std::vector<std::vector<int>> out;
  if (scan.parts[first].extents(0) > max_piece ||
      scan.parts[first].area > kMaxPieceAreaFraction * att.area)
    return out;
  auto touches = [&](int id) {
    for (int a : att.parts) {
      if (partConnection(scan, id, a) != Connection::kDisconnected) return true;
      if (const PartRelation* r = scan.relation(id, a); r && r->min_distance <= gap) return true;
    }
    return false;
  };
  if (!touches(first)) return out;
  std::vector<int> chain = {first};
  auto usable = [&](int id) {
    return !contains(att.parts, id) && scan.parts[id].area <= kMaxPieceAreaFraction * att.area &&
           scan.parts[id].extents(0) <= max_piece &&
           std::find(chain.begin(), chain.end(), id) == chain.end();
  };
  std::function<void()> extend = [&] {
    if (chain.size() >= kMaxHandlePieces) return;
    for (const PrimitivePart& next : scan.parts) {
      const Connection c = partConnection(scan, chain.back(), next.id);
      if (c == Connection::kDisconnected || !usable(next.id)) continue;
      chain.push_back(next.id);
      std::vector<int> ids = chain;
      std::sort(ids.begin(), ids.end());
      if (touches(next.id) && std::find(out.begin(), out.end(), ids) == out.end())
        out.push_back(ids);
      extend();
      chain.pop_back();
    }
  };
  extend();
  return out;
}

/// The pieces `ids` fitted as one part (object frame).
PrimitivePart joinedPieces(const SegmentedScan& scan, const std::vector<int>& ids) {
  std::vector<int> idx;
  double roughness = 0;
  for (int id : ids) {
    const PrimitivePart& p = scan.parts[id];
    idx.insert(idx.end(), p.point_indices.begin(), p.point_indices.end());
    roughness = std::max(roughness, p.roughness);
  }
  std::sort(idx.begin(), idx.end());
  PartFitOptions options;
  options.fit_quadric = false;  // grading reads the frame, size and kind only
  PrimitivePart joined = fitPart(scan.points, idx, scan.sensor_origin, options);
  joined.roughness = std::max(joined.roughness, roughness);
  return joined;
}

std::vector<Hypothesis> proposeHandle(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  const double gap = call.params.number("max_attachment_gap");
  const Cue* cue = call.cues.find(cues::kAttachment);
  std::vector<Hypothesis> out;
  const Attachment cued = cue ? makeAttachment(scan, cue->parts, gap) : Attachment{};
  std::vector<std::vector<int>> joined;  // chains graded so far
  // A piece of a handle is no longer than the whole loop: its grip and the two offsets
  // out to it and back (the largest the class allows).
  const double max_piece = call.params.distribution("grasp_length").upper() +
                           2 * call.params.distribution("offset").upper();
  auto grade = [&](const PrimitivePart& h, const std::vector<int>& ids, const Attachment& att) {
    forPatterns(call, "two_sided", [&](const DesignPattern& pat, int rank, double prior) {
      out.push_back(gradeHandle(call, h, ids, att, pat, rank, prior));
    });
    forPatterns(call, "one_sided", [&](const DesignPattern& pat, int rank, double prior) {
      out.push_back(gradeHandle(call, h, ids, att, pat, rank, prior));
    });
  };
  for (const PrimitivePart& h : scan.parts) {
    if (cue && contains(cue->parts, h.id)) continue;
    Attachment att = cued;
    if (!cue) {
      const int a = findAttachment(call, h, gap);
      if (a < 0) continue;  // nothing to be a handle of
      att = makeAttachment(scan, {a}, gap);
    }
    grade(h, {h.id}, att);
    for (const std::vector<int>& ids : pieceChains(scan, h.id, att, max_piece, gap)) {
      if (std::find(joined.begin(), joined.end(), ids) != joined.end()) continue;
      joined.push_back(ids);
      grade(joinedPieces(scan, ids), ids, att);
    }
  }
  return finishHypotheses(std::move(out));
}

/// Parts recorded as adjacent to (connected or occluded with) a larger part — or, with
/// an attachment cue, to one of its parts — times the number of allowed patterns.
double estimateHandle(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  const Cue* cue = call.cues.find(cues::kAttachment);
  std::vector<char> cand(scan.parts.size(), 0);
  for (const PartRelation& r : scan.relations) {
    if (r.connection == Connection::kDisconnected) continue;
    if (cue) {
      if (contains(cue->parts, r.a) && !contains(cue->parts, r.b)) cand[r.b] = 1;
      if (contains(cue->parts, r.b) && !contains(cue->parts, r.a)) cand[r.a] = 1;
    } else {
      cand[scan.parts[r.a].area < scan.parts[r.b].area ? r.a : r.b] = 1;
    }
  }
  double n = 0;
  for (char c : cand) n += c;
  return n * double(call.patterns.size());
}

}  // namespace

RecognizerImpl handleImpl() {
  return {"handle", proposeHandle, estimateHandle, "parts connected to another part"};
}

}  // namespace fclass
