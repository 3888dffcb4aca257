// off_ground_support (paper 4.3.1: the in-the-air support, "realized by two wings having
// the same surface and size ... the two wings share the same normal").
//
// Realization wing_pair: every pair of plates passing wingObstacle (wing.h) with
// deformation ≤ 0.1. Hard tests: the larger area is at most max_size_ratio times the
// smaller; the normals are within max_normal_angle; with an attachment cue, both touch
// it (gap ≤ max_attachment_gap or occlusion) and lie on opposite sides of its axis (the
// cue's point and direction).
// Measured and graded: wing_area and wing_span of each wing (both enter the mean);
// recorded: size_ratio, normal_angle.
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
                        "largest ratio of the larger to the smaller wing area"),
      ParamSpec::quantity("max_normal_angle", Dimension::kAngle, 0.2618,
                          "largest angle between the two wings' normals"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap between each wing and the attachment"),
  };
  s.realizations = {{"wing_pair", "two plates on opposite sides of the attachment", {}}};
  s.cues_read = {cues::kAttachment};
  s.cues_written = {cues::kWingNormal, cues::kAttachment};
  s.implemented = true;
  return s;
}

namespace {

/// Largest deformation of a wing plate.
constexpr double kWingMaxDeformation = 0.1;

std::vector<Hypothesis> proposeOffGroundSupport(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  const ParamSet& P = call.params;
  const Cue* att = call.cues.find(cues::kAttachment);
  const std::vector<int> attachment = att ? att->parts : std::vector<int>{};
  std::vector<int> wings;
  for (const PrimitivePart& p : scan.parts)
    if (wingObstacle(scan, p, attachment, kWingMaxDeformation, P.number("max_attachment_gap"))
            .empty())
      wings.push_back(p.id);
  std::vector<Hypothesis> out;
  forPatterns(call, "wing_pair", [&](const DesignPattern& pat, int rank, double prior) {
    for (size_t i = 0; i < wings.size(); ++i)
      for (size_t j = i + 1; j < wings.size(); ++j) {
        const PrimitivePart& a = scan.parts[wings[i]];
        const PrimitivePart& c = scan.parts[wings[j]];
        HypothesisBuilder b({a.id, c.id}, pat, rank, prior);
        const double ratio = std::max(a.area, c.area) / std::max(std::min(a.area, c.area), 1e-12);
        const double angle = undirectedAngle(a.direction, c.direction);
        b.record("size_ratio", ratio);
        b.record("normal_angle", angle);
        b.require(ratio <= P.number("max_size_ratio"),
                  "wing areas differ by a factor " + formatSi(ratio, Dimension::kNone) +
                      " (at most max_size_ratio " +
                      formatSi(P.number("max_size_ratio"), Dimension::kNone) + ")");
        b.require(angle <= P.number("max_normal_angle"),
                  "wing normals " + formatSi(angle, Dimension::kAngle) + " apart (at most " +
                      formatSi(P.number("max_normal_angle"), Dimension::kAngle) + ")");
        if (att) {
          const Eigen::Vector3d axis = att->direction.normalized();
          Eigen::Vector3d ra = a.centroid - att->point, rc = c.centroid - att->point;
          ra -= ra.dot(axis) * axis;
          rc -= rc.dot(axis) * axis;
          b.require(ra.dot(rc) < 0, "both wings lie on the same side of the attachment");
        }
        b.measure("wing_area", a.area, P.distribution("wing_area"));
        b.measure("wing_area_2", c.area, P.distribution("wing_area"));
        b.measure("wing_span", a.extents(0), P.distribution("wing_span"));
        b.measure("wing_span_2", c.extents(0), P.distribution("wing_span"));
        Eigen::Vector3d n =
            a.direction + (a.direction.dot(c.direction) >= 0 ? 1.0 : -1.0) * c.direction;
        if (n.z() < 0) n = -n;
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

/// P·(P − 1)/2 for P plates.
double estimateOffGroundSupport(const RecognizerCall& call) {
  int plates = 0;
  for (const PrimitivePart& p : call.scan.parts) plates += p.kind == PartKind::kPlate ? 1 : 0;
  return choose(plates, 2);
}

}  // namespace

RecognizerImpl offGroundSupportImpl() {
  return {"off_ground_support", proposeOffGroundSupport, estimateOffGroundSupport,
          "pairs of plates"};
}

}  // namespace fclass
