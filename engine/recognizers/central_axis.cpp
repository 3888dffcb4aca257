// central_axis (paper 4.3.1: "mainly realized by a stick, which is eventually
// deformed"; the part of a symmetric object that the other parts are attached to).
//
// Realizations: straight_stick: every proper stick; deformed_stick: every deformed
// stick with deformation ≤ max_deformation, and every plate fitted by a cylinder or cone
// at least three diameters long (a body of revolution seen from one side);
// collinear_chain: every chain of three connected parts in a line — a middle part with
// one part on either side of it along the axis the three fit as one stick, both ends
// lying along it (their long axes within kMaxChainAngle of it, their centres within the
// stick's thickness of its line) — the three parts' principal box, a straight stick: an
// axis the segmentation cut where other parts cross it (a fuselage at its wings' roots).
// Measured and graded: length, thickness (diameter), tilt (angle between the axis and
// up, [0, 90] deg). A straight stick's seen length is a lower bound where the view cut it
// short (DESIGN.md, "Evidence, not absence": a shaft under a canopy): beyond each end the
// axis goes on while the space oracle did not see its stretch free (at most kMaxSeenFree
// of each step), up to the first other part it runs into, the ground, the bounds of the
// object's parts, or the length distribution's upper bound. The length graded is the best within
// [seen, seen + unseen], and the share of it not seen lowers the grade by half. Cues read: none.
// Cues written: attachment (the axis part, point = its centroid, direction = its axis, value = its
// length) and, when the axis went on unseen above its seen top, support_top (the point where it
// then ends: what a relation measures a supported part against).
#include "engine/recognizers/central_axis.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/parts/part_fitting.h"
#include "engine/parts/strided_sample.h"
#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec centralAxisSpec() {
  ComponentSpec s;
  s.id = "central_axis";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a possibly deformed stick that the object's other parts are attached to";
  s.cost = 0.5;
  s.params = {
      ParamSpec::distribution("length", Dimension::kLength, "length along the axis",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("thickness", Dimension::kLength, "diameter across the axis",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("tilt", Dimension::kAngle,
                              "angle between the axis and up (90 deg = horizontal)",
                              Distribution::uniform(0.0, 1.5708, Dimension::kAngle)),
      ParamSpec::number("max_deformation", 0.2, 0.0, 1.0, "largest bending level allowed"),
  };
  s.realizations = {
      {"straight_stick", "one proper stick", {}},
      {"deformed_stick", "one bent stick (a fuselage, a curved shaft)", {}},
      {"collinear_chain",
       "three connected parts in a line, fitted as one stick (an axis cut where other parts "
       "cross it)",
       {}},
  };
  s.cues_written = {cues::kAttachment, cues::kSupportTop};
  s.implemented = true;
  return s;
}

namespace {

/// Plates count as a deformed axis when their cylinder is this many diameters long.
constexpr double kMinAxisAspect = 3.0;

struct AxisShape {
  bool ok = false, deformed = false;
  double length = 0, thickness = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

/// A step of an axis's unseen continuation holds it when at most this much of the step
/// was seen free (as a hidden leg's column, support_to_ground).
constexpr double kMaxSeenFree = 0.3;
/// Samples of the length interval [seen, seen + unseen] the best grade is looked for at.
constexpr int kLengthSamples = 32;
/// Longest unseen continuation looked for (m): the tallest axes the classes describe
/// (a 2.5 m pole under a patio canopy) are all seen over some of their length.
constexpr double kMaxContinuation = 3.0;

/// Where the axis through `end` along the unit `dir` goes on unseen: steps of the axis's
/// thickness (at least 1 cm) while at most kMaxSeenFree of a 3 x 3 layer of samples
/// across the step's middle was seen free, at most `limit` (m), inside `object` (the
/// bounds of the object's parts) and never below the band removed with the floor. Stops
/// after the first step whose box holds scan points of another part (the axis meets it
/// there). Returns the length gone on (m); 0 without a space oracle.
double unseenContinuation(const RecognizerCall& call, const PrimitivePart& p,
                          const Eigen::Vector3d& end, const Eigen::Vector3d& dir, double width,
                          double limit, const Eigen::AlignedBox3d& object) {
  if (!call.space || limit <= 0) return 0;
  const double step = std::max(0.01, width);
  const Eigen::Vector3d u = dir.unitOrthogonal(), v = dir.cross(u);
  // Whether the step starting `gone` along the axis may go on: inside the object, above
  // the floor's band, not seen free.
  auto unseen = [&](double at) {
    const Eigen::Vector3d centre = end + dir * (at + 0.5 * step);
    if (!object.contains(centre)) return false;
    if (centre.z() - 0.5 * step < call.scan.removedHeightAt(centre) + 0.01) return false;
    int free = 0;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        free += call.space->query(centre + (a * u + b * v) * (step / 3)) == SpaceState::kFree;
    return free <= kMaxSeenFree * 9;
  };
  if (step > limit || !unseen(0)) return 0;  // most ends: seen where they stop
  // One pass over the scan: the points of other parts in the corridor the steps cover,
  // by their distance along the axis.
  std::vector<double> others;
  for (size_t i = 0; i < call.scan.points.size(); ++i) {
    const int part = i < call.scan.point_part.size() ? call.scan.point_part[i] : -1;
    if (part < 0 || part == p.id) continue;
    const Eigen::Vector3d d = call.scan.points[i] - end;
    const double t = d.dot(dir);
    if (t < 0 || t > limit) continue;
    if (std::abs(d.dot(u)) <= 0.5 * step && std::abs(d.dot(v)) <= 0.5 * step) others.push_back(t);
  }
  std::sort(others.begin(), others.end());
  double gone = 0;
  while (gone + step <= limit && (gone == 0 || unseen(gone))) {
    // another part's points in this step's box: the axis meets it here
    const auto first = std::lower_bound(others.begin(), others.end(), gone);
    const bool meets = first != others.end() && *first <= gone + step;
    gone += step;
    if (meets) break;
  }
  return gone;
}

/// Largest angle (rad) between a chain's end part's long axis and the chain's axis: 30
/// deg, the end pieces of a cut axis lie along it (a wing crossing it is at 60-90 deg).
constexpr double kMaxChainAngle = M_PI / 6;

/// A chain of parts fitted as one (collinear_chain): its parts (sorted) and the fit.
struct Chain {
  std::vector<int> ids;
  PrimitivePart joined;
};

/// Largest angle (rad) between an end part's long axis and the line through the two end
/// parts' centroids for the chain to be fitted at all: the fitted axis runs within a few
/// degrees of that line when the ends lie along it, so kMaxChainAngle plus 15 deg of slack
/// keeps every chain the fit could accept while a wing or a leg met across the middle
/// (60-90 deg) is never fitted.
constexpr double kMaxChainLineAngle = kMaxChainAngle + M_PI / 12;

/// The triples (end, middle, end) worth fitting as one stick: the middle part connected
/// to both ends, the ends' long axes along the line through their centroids
/// (kMaxChainLineAngle), and the middle's centroid between the ends along that line and
/// within the widest of the three parts' cross extents of it. Read from the parts'
/// frames and the relations list only, so the chains an object of many parts offers are
/// pruned before any point is fitted.
std::vector<std::array<int, 3>> chainCandidates(const SegmentedScan& scan) {
  const int n = static_cast<int>(scan.parts.size());
  std::vector<std::vector<int>> neighbours(n);
  for (const PartRelation& r : scan.relations)
    if (r.connection == Connection::kConnected && r.a >= 0 && r.b >= 0 && r.a < n && r.b < n &&
        r.a != r.b) {
      neighbours[r.a].push_back(r.b);
      neighbours[r.b].push_back(r.a);
    }
  std::vector<std::array<int, 3>> out;
  for (int mid = 0; mid < n; ++mid) {
    std::vector<int>& nb = neighbours[mid];
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    const PrimitivePart& m = scan.parts[mid];
    for (size_t x = 0; x < nb.size(); ++x)
      for (size_t y = x + 1; y < nb.size(); ++y) {
        const PrimitivePart &a = scan.parts[nb[x]], &c = scan.parts[nb[y]];
        const Eigen::Vector3d d = c.centroid - a.centroid;
        const double span = d.norm();
        if (!(span > 0)) continue;
        const Eigen::Vector3d line = d / span;
        if (undirectedAngle(a.axes.col(0), line) > kMaxChainLineAngle ||
            undirectedAngle(c.axes.col(0), line) > kMaxChainLineAngle)
          continue;
        const Eigen::Vector3d to_mid = m.centroid - a.centroid;
        const double along = to_mid.dot(line);
        if (along <= 0 || along >= span) continue;
        const double across = (to_mid - along * line).norm();
        const double widest = std::max({a.extents(1), m.extents(1), c.extents(1)});
        if (across > widest) continue;
        out.push_back({nb[x], mid, nb[y]});
      }
  }
  return out;
}

/// Points a chain's principal box is read from (an even stride over its parts' points):
/// 2000 points put the trimmed extents within a fraction of a percent of the full set's,
/// while a bed's mattress chain of 15 000 points costs an eighth.
constexpr int kMaxChainBoxPoints = 2000;

/// The collinear chains of `scan` (see the header comment), each once. A chain is one
/// straight stick when its elongation reaches PartFitOptions' stick_elongation: fitPart's
/// measure max(e0/e1, L²/area), with the three parts' principal box for the extents, the
/// box's length for L (a cut fuselage or shaft is straight) and the sum of the parts'
/// areas. Its thickness is that area over the length, the mean width: the middle piece
/// holds the roots of what crosses the axis and is wider than the axis. A box and a sum
/// is what a chain of many thousand points can afford for every candidate.
std::vector<Chain> collinearChains(const SegmentedScan& scan) {
  std::vector<Chain> out;
  const PartFitOptions fit;
  for (const std::array<int, 3>& t : chainCandidates(scan)) {
    const PrimitivePart &a = scan.parts[t[0]], &c = scan.parts[t[2]];
    std::vector<int> idx;
    for (int id : t)
      idx.insert(idx.end(), scan.parts[id].point_indices.begin(),
                 scan.parts[id].point_indices.end());
    std::sort(idx.begin(), idx.end());
    const PrincipalBox box =
        principalBox(scan.points, stridedSample(idx, kMaxChainBoxPoints), fit.trim_fraction);
    double area = 0;
    for (int id : t) area += scan.parts[id].area;
    const double e0 = box.extents(0), e1 = std::max(box.extents(1), 1e-9);
    if (!(area > 0) || std::max(e0 / e1, e0 * e0 / area) < fit.stick_elongation) continue;
    const Eigen::Vector3d u = box.axes.col(0).normalized();
    const Eigen::Vector3d centre = scan.parts[t[1]].centroid;
    const double sa = (a.centroid - centre).dot(u), sc = (c.centroid - centre).dot(u);
    if (sa * sc >= 0) continue;  // both ends on one side: no line through the middle
    bool aligned = true;
    for (const PrimitivePart* end : {&a, &c}) {
      const Eigen::Vector3d off =
          (end->centroid - box.centroid) - (end->centroid - box.centroid).dot(u) * u;
      aligned = aligned && undirectedAngle(end->axes.col(0), u) <= kMaxChainAngle &&
                off.norm() <= box.extents(1);
    }
    if (!aligned) continue;
    PrimitivePart joined;
    joined.kind = PartKind::kStick;
    joined.point_indices = std::move(idx);
    joined.centroid = box.centroid;
    joined.box_center = box.center;
    joined.axes = box.axes;
    joined.extents = box.extents;
    joined.area = area;
    joined.length = e0;
    joined.thickness = area / e0;
    joined.direction = u;
    std::vector<int> ids(t.begin(), t.end());
    std::sort(ids.begin(), ids.end());
    out.push_back({ids, std::move(joined)});
  }
  return out;
}

AxisShape axisShape(const PrimitivePart& p) {
  AxisShape a;
  if (p.kind == PartKind::kStick) {
    a = {true, p.deformed, p.length, p.thickness, p.direction};
  } else if ((p.quadric.type == QuadricType::kCylinder || p.quadric.type == QuadricType::kCone) &&
             p.quadric.radius > 0 && p.extents(0) >= kMinAxisAspect * 2 * p.quadric.radius &&
             undirectedAngle(p.quadric.axis, p.axes.col(0)) < M_PI / 6) {
    a = {true, true, p.extents(0), 2 * p.quadric.radius, p.quadric.axis};
  }
  return a;
}

std::vector<Hypothesis> proposeCentralAxis(const RecognizerCall& call) {
  const ParamSet& P = call.params;
  std::vector<Hypothesis> out;
  std::vector<int> all;
  for (const PrimitivePart& p : call.scan.parts) all.push_back(p.id);
  const Eigen::AlignedBox3d object = partsBounds(call.scan, all);
  auto grade = [&](const PrimitivePart& p, const std::vector<int>& ids, const AxisShape& a,
                   const DesignPattern& pat, int rank, double prior) {
    HypothesisBuilder b(ids, pat, rank, prior);
    b.record("deformation", p.deformation);
    if (pat.realization == "deformed_stick")
      b.require(p.deformation <= P.number("max_deformation"),
                "deformation " + formatSi(p.deformation, Dimension::kNone) +
                    " above max_deformation " +
                    formatSi(P.number("max_deformation"), Dimension::kNone));
    // The seen length is a lower bound where the axis goes on unseen beyond its ends.
    const Distribution& length = P.distribution("length");
    double up = 0, down = 0;
    Eigen::Vector3d top = upperEnd(p);
    if (p.kind == PartKind::kStick && !p.deformed && ids.size() == 1) {
      // A straight stick's ends are where its box ends along its axis (not the higher
      // and lower of its points: a level stick has no higher end).
      Eigen::Vector3d dir = p.axes.col(0).normalized();
      if (dir.z() < 0) dir = -dir;
      const Eigen::Vector3d half = dir * (0.5 * p.extents(0));
      top = p.box_center + half;
      const double room = std::clamp(length.upper() - a.length, 0.0, kMaxContinuation);
      up = unseenContinuation(call, p, top, dir, a.thickness, room, object);
      down = unseenContinuation(call, p, p.box_center - half, -dir, a.thickness, room - up, object);
      top += dir * up;
    }
    double best = a.length;
    if (up + down > 0)
      for (int k = 0; k <= kLengthSamples; ++k) {
        const double l = a.length + (up + down) * k / kLengthSamples;
        if (length.grade(l) > length.grade(best)) best = l;
      }
    b.record("length_seen", a.length);
    b.record("length_unseen", up + down);
    b.measure("length", best, length);
    if (best > a.length)
      b.factor("unseen_length", 1 - 0.5 * (best - a.length) / best,
               "too much of the axis's length unseen");
    b.measure("thickness", a.thickness, P.distribution("thickness"));
    b.measure("tilt", tiltFromUp(a.axis), P.distribution("tilt"));
    Cue c;
    c.id = cues::kAttachment;
    c.point = p.centroid;
    c.direction = a.axis.normalized();
    c.value = best;
    b.addCue(c);
    if (up > 0) {
      Cue t;
      t.id = cues::kSupportTop;
      t.points = {top};
      t.point = top;
      t.value = top.z();
      b.addCue(t);
    }
    out.push_back(b.finish());
  };
  for (const PrimitivePart& p : call.scan.parts) {
    const AxisShape a = axisShape(p);
    if (!a.ok) continue;
    forPatterns(call, a.deformed ? "deformed_stick" : "straight_stick",
                [&](const DesignPattern& pat, int rank, double prior) {
                  grade(p, {p.id}, a, pat, rank, prior);
                });
  }
  if (usesRealization(call, "collinear_chain"))
    for (const Chain& chain : collinearChains(call.scan)) {
      const PrimitivePart& j = chain.joined;
      const AxisShape a{true, j.deformed, j.length, j.thickness, j.direction};
      forPatterns(call, "collinear_chain", [&](const DesignPattern& pat, int rank, double prior) {
        grade(j, chain.ids, a, pat, rank, prior);
      });
    }
  return finishHypotheses(std::move(out));
}

/// The number of sticks (each is one axis hypothesis), plus, for collinear_chain, the
/// chains worth fitting (chainCandidates).
double estimateCentralAxis(const RecognizerCall& call) {
  double n = 0;
  for (const PrimitivePart& p : call.scan.parts) n += p.kind == PartKind::kStick ? 1 : 0;
  if (usesRealization(call, "collinear_chain"))
    n += static_cast<double>(chainCandidates(call.scan).size());
  return n;
}

}  // namespace

RecognizerImpl centralAxisImpl() {
  return {"central_axis", proposeCentralAxis, estimateCentralAxis,
          "sticks, and chains of three connected parts in a line"};
}

}  // namespace fclass
