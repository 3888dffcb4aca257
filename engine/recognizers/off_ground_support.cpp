// off_ground_support (paper 4.3.1: the in-the-air support, "realized by two wings having
// the same surface and size ... the two wings share the same normal").
//
// Realization wing_pair: every pair of wing surfaces (plates or flat strips, wing.h)
// passing wingObstacle with deformation ≤ 0.1; fewer than two give one rejected
// hypothesis that says what every other part lacks. Hard tests: the wings' sizes differ
// at most by max_size_ratio, as a length: with an attachment cue the ratio of their
// reaches from its axis (a tip stands where it stands however much of the wing the view
// foreshortens, the fuselage hides or the segmentation joins to the fuselage), without
// one the larger of their spans' ratio and the square root of their areas' ratio (one
// view foreshortens or half hides the far wing: its seen area shrinks with both its span
// and its chord, its span alone with its length); the normals (wingNormal) are within
// max_normal_angle; with an attachment cue, both touch it (gap ≤ max_attachment_gap,
// occlusion or the removed band: wingObstacle) and lie on opposite sides of its axis
// (the cue's point and direction).
// With an attachment cue, each wing also reaches out from its axis at least half its own
// length (kMinWingReach).
// Measured and graded: wing_area and wing_span of each wing (both enter the mean),
// wing_tilt (the mean normal's angle from up);
// recorded: size_ratio, normal_angle, reach and reach_2.
// Cue read: attachment. Cues written: wing_normal (the wings, their mean normal),
// attachment (the wings).
#include "engine/recognizers/off_ground_support.h"

#include <algorithm>
#include <cmath>

#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/recognizers/wing.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec offGroundSupportSpec() {
  ComponentSpec s;
  s.id = "off_ground_support";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "two wings of the same size and surface that share a normal";
  s.cost = 2.0;
  s.params = {
      ParamSpec::distribution("wing_area", Dimension::kArea, "visible area of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::distribution("wing_span", Dimension::kLength, "span of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::number("max_size_ratio", 1.6, 1.0, 100.0,
                        "largest ratio of the wings' sizes as lengths: their reaches from the "
                        "attachment's axis, or without one the larger of their spans' ratio "
                        "and the square root of their areas' ratio"),
      ParamSpec::quantity("max_normal_angle", Dimension::kAngle, 0.2618,
                          "largest angle between the two wings' normals"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap between each wing and the attachment"),
      ParamSpec::distribution("wing_tilt", Dimension::kAngle,
                              "angle between the wings' mean normal and up (0 = level)",
                              Distribution::uniform(0.0, 1.5708, Dimension::kAngle)),
  };
  s.realizations = {
      {"wing_pair", "two plates or flat strips on opposite sides of the attachment", {}}};
  s.cues_read = {cues::kAttachment};
  s.cues_written = {cues::kWingNormal, cues::kAttachment};
  s.implemented = true;
  return s;
}

namespace {

/// Largest deformation of a wing plate.
constexpr double kWingMaxDeformation = 0.1;
/// Largest distance between the two wings' centres along their normal, as a fraction of
/// their mean span: their planes meet at the fuselage and a symmetric dihedral raises
/// both centres alike. A tenth allows one wing cut short at its root or tip (its centre
/// moves 30 % of the span along a 10-degree dihedral: 5 %); the wing pairs of the models
/// measured lie within 5 %, two faces of a box a box's depth apart.
constexpr double kMaxWingPlaneOffset = 0.1;
/// Largest angle (rad) between the attachment's axis and the wings' plane: 30 deg.
constexpr double kMaxAxisToWingPlane = 0.5236;
/// Each wing reaches out from the attachment's axis at least this fraction of its own
/// length (its farthest point's distance from the axis over its extent 0): a straight
/// wing reaches its span, a wing swept 45 deg 0.7 of it, a half delta whose root chord
/// is its longest side about 0.55 of that; a strip lying along the axis reaches out
/// only its own width.
constexpr double kMinWingReach = 0.5;

std::vector<Hypothesis> proposeOffGroundSupport(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  const ParamSet& P = call.params;
  const Cue* att = call.cues.find(cues::kAttachment);
  const std::vector<int> attachment = att ? att->parts : std::vector<int>{};
  std::vector<int> wings;
  std::string obstacles;  // why the parts that are not the attachment's are no wings
  for (const PrimitivePart& p : scan.parts) {
    const std::string why =
        wingObstacle(scan, p, attachment, kWingMaxDeformation, P.number("max_attachment_gap"));
    if (why.empty())
      wings.push_back(p.id);
    else if (!contains(attachment, p.id))
      obstacles += "; part " + std::to_string(p.id) + ": " + why;
  }
  std::vector<Hypothesis> out;
  if (wings.size() < 2 && !scan.parts.empty()) {
    if (obstacles.empty())
      obstacles = "; every other part is the attachment's " + idList(attachment);
    // No pair to grade: say what each other part lacks (a wing merged with the
    // fuselage is "not a plate or a flat strip" or the attachment itself, one cut off
    // from it "not connected").
    forPatterns(call, "wing_pair", [&](const DesignPattern& pat, int rank, double prior) {
      HypothesisBuilder b(wings, pat, rank, prior);
      b.require(false, std::to_string(wings.size()) + " wing surface" +
                           (wings.size() == 1 ? " (part " + std::to_string(wings[0]) + ")" : "s") +
                           ", two needed" + obstacles);
      out.push_back(b.finish());
    });
    return finishHypotheses(std::move(out));
  }
  forPatterns(call, "wing_pair", [&](const DesignPattern& pat, int rank, double prior) {
    for (size_t i = 0; i < wings.size(); ++i)
      for (size_t j = i + 1; j < wings.size(); ++j) {
        const PrimitivePart& a = scan.parts[wings[i]];
        const PrimitivePart& c = scan.parts[wings[j]];
        HypothesisBuilder b({a.id, c.id}, pat, rank, prior);
        const double area_ratio =
            std::max(a.area, c.area) / std::max(std::min(a.area, c.area), 1e-12);
        const double span_ratio = std::max(a.extents(0), c.extents(0)) /
                                  std::max(std::min(a.extents(0), c.extents(0)), 1e-12);
        // With the fuselage's axis known, a wing's size is its reach from the axis: the
        // tip stands where it stands however much of the wing the view foreshortens,
        // the fuselage hides or the segmentation gives to the fuselage; without it, the
        // larger of the spans' ratio and the areas' as a length.
        double reach[2] = {0, 0};
        if (att) {
          const Eigen::Vector3d axis = att->direction.normalized();
          for (int k = 0; k < 2; ++k)
            for (int q : (k ? c : a).point_indices) {
              const Eigen::Vector3d r = scan.points[q] - att->point;
              reach[k] = std::max(reach[k], (r - r.dot(axis) * axis).norm());
            }
        }
        const double ratio =
            att ? std::max(reach[0], reach[1]) / std::max(std::min(reach[0], reach[1]), 1e-12)
                : std::max(span_ratio, std::sqrt(area_ratio));
        const Eigen::Vector3d na = wingNormal(a), nc = wingNormal(c);
        const double angle = undirectedAngle(na, nc);
        b.record("size_ratio", ratio);
        b.record("normal_angle", angle);
        b.require(ratio <= P.number("max_size_ratio"),
                  "wing sizes differ by a factor " + formatSi(ratio, Dimension::kNone) +
                      (att ? " (reaches from the attachment's axis " +
                                 formatSi(reach[0], Dimension::kLength) + " and " +
                                 formatSi(reach[1], Dimension::kLength)
                           : " (spans " + formatSi(span_ratio, Dimension::kNone) + ", areas " +
                                 formatSi(area_ratio, Dimension::kNone)) +
                      "; at most max_size_ratio " +
                      formatSi(P.number("max_size_ratio"), Dimension::kNone) + ")");
        b.require(angle <= P.number("max_normal_angle"),
                  "wing normals " + formatSi(angle, Dimension::kAngle) + " apart (at most " +
                      formatSi(P.number("max_normal_angle"), Dimension::kAngle) + ")");
        // One plane through the fuselage holds both wings: their centres lie on it,
        // dihedral raising both alike; two parallel faces of a box lie a box apart.
        const Eigen::Vector3d mean_normal = (na + (na.dot(nc) >= 0 ? 1.0 : -1.0) * nc).normalized();
        const double offset = std::abs((c.centroid - a.centroid).dot(mean_normal));
        const double span = 0.5 * (a.extents(0) + c.extents(0));
        b.record("plane_offset", offset);
        b.require(offset <= kMaxWingPlaneOffset * span,
                  "the wings lie in planes " + formatSi(offset, Dimension::kLength) +
                      " apart (at most " + formatSi(kMaxWingPlaneOffset, Dimension::kNone) +
                      " of their mean span " + formatSi(span, Dimension::kLength) + ")");
        if (att) {
          const Eigen::Vector3d axis = att->direction.normalized();
          Eigen::Vector3d ra = a.centroid - att->point, rc = c.centroid - att->point;
          ra -= ra.dot(axis) * axis;
          rc -= rc.dot(axis) * axis;
          b.require(ra.dot(rc) < 0, "both wings lie on the same side of the attachment");
          for (int k = 0; k < 2; ++k) {
            const PrimitivePart& w = k ? c : a;
            b.record(k ? "reach_2" : "reach", reach[k]);
            b.require(reach[k] >= kMinWingReach * w.extents(0),
                      "wing " + std::to_string(w.id) + " reaches only " +
                          formatSi(reach[k], Dimension::kLength) + " out from the attachment's " +
                          "axis (at least " + formatSi(kMinWingReach, Dimension::kNone) +
                          " of its length " + formatSi(w.extents(0), Dimension::kLength) + ")");
          }
          // The wings' plane holds the attachment's axis (a fuselage: the wings' incidence
          // is a few degrees; the rest allows a merged or curved fuselage's axis).
          const double across = std::asin(std::min(1.0, std::abs(axis.dot(mean_normal))));
          b.record("axis_to_plane", across);
          b.require(across <= kMaxAxisToWingPlane,
                    "the attachment's axis leaves the wings' plane at " +
                        formatSi(across, Dimension::kAngle) + " (at most " +
                        formatSi(kMaxAxisToWingPlane, Dimension::kAngle) + ")");
        }
        b.measure("wing_area", a.area, P.distribution("wing_area"));
        b.measure("wing_area_2", c.area, P.distribution("wing_area"));
        b.measure("wing_span", a.extents(0), P.distribution("wing_span"));
        b.measure("wing_span_2", c.extents(0), P.distribution("wing_span"));
        Eigen::Vector3d n = na + (na.dot(nc) >= 0 ? 1.0 : -1.0) * nc;
        if (n.z() < 0) n = -n;
        b.measure("wing_tilt", tiltFromUp(n), P.distribution("wing_tilt"));
        Cue wn;
        wn.id = cues::kWingNormal;
        wn.direction = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
        wn.point = (a.centroid + c.centroid) / 2;
        b.addCue(wn);
        Cue at;
        at.id = cues::kAttachment;
        at.point = wn.point;
        at.direction = wn.direction;
        b.addCue(at);
        out.push_back(b.finish());
      }
  });
  return finishHypotheses(std::move(out));
}

/// P·(P − 1)/2 for P wing surfaces (plates and flat strips).
double estimateOffGroundSupport(const RecognizerCall& call) {
  int plates = 0;
  for (const PrimitivePart& p : call.scan.parts) plates += isWingSurface(p) ? 1 : 0;
  return choose(plates, 2);
}

}  // namespace

RecognizerImpl offGroundSupportImpl() {
  return {"off_ground_support", proposeOffGroundSupport, estimateOffGroundSupport,
          "pairs of plates and flat strips"};
}

}  // namespace fclass
