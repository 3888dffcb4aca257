// stabilizer (paper 4.3.1: "for vertical stability, one small wing suffices. For
// horizontal stability, however, two small wings of similar size are required").
//
// Realizations: single_fin: every plate, flat strip or stick passing wingObstacle (wing.h,
// deformation ≤ 0.1; a small fin seen edge-on is a stick);
// fin_pair: every pair of them whose areas differ at most by max_size_ratio and whose
// normals are within max_normal_angle. Plates of the wing_normal cue (the wings) are
// never stabilizers.
// Measured and graded: area and span of each plate.
// Cues read: attachment (the plates must touch it), wing_normal (excludes the wings).
// Cues written: none.
#include "engine/recognizers/stabilizer.h"

#include <algorithm>

#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/recognizers/wing.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec stabilizerSpec() {
  ComponentSpec s;
  s.id = "stabilizer";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a small wing (vertical stability) or two similar small wings (horizontal)";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("area", Dimension::kArea, "visible area of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::distribution("span", Dimension::kLength, "span of each wing",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap to the attachment"),
  };
  s.realizations = {
      {"single_fin", "one small plate (vertical stabilizer)", {}},
      {"fin_pair",
       "two similar small plates sharing a normal (horizontal stabilizer)",
       {ParamSpec::number("max_size_ratio", 1.6, 1.0, 100.0,
                          "largest ratio of the larger to the smaller area"),
        ParamSpec::quantity("max_normal_angle", Dimension::kAngle, 0.2618,
                            "largest angle between the two normals")}},
  };
  s.cues_read = {cues::kAttachment, cues::kWingNormal};
  s.implemented = true;
  return s;
}

namespace {

constexpr double kFinMaxDeformation = 0.1;

std::vector<Hypothesis> proposeStabilizer(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  const ParamSet& P = call.params;
  const Cue* att = call.cues.find(cues::kAttachment);
  const Cue* wing = call.cues.find(cues::kWingNormal);
  const std::vector<int> attachment = att ? att->parts : std::vector<int>{};
  // fins: plates and flat strips (a pair shares a normal); single: those and every stick
  // (one small fin is thin and, seen from above, edge-on: the segmentation cannot tell
  // its thickness from its height and calls it a stick, straight or bent).
  std::vector<int> fins, single;
  for (const PrimitivePart& p : scan.parts) {
    if (wing && contains(wing->parts, p.id)) continue;
    const double gap = P.number("max_attachment_gap");
    if (wingObstacle(scan, p, attachment, kFinMaxDeformation, gap).empty()) fins.push_back(p.id);
    if (wingObstacle(scan, p, attachment, kFinMaxDeformation, gap, true).empty())
      single.push_back(p.id);
  }
  std::vector<Hypothesis> out;
  forPatterns(call, "single_fin", [&](const DesignPattern& pat, int rank, double prior) {
    for (int id : single) {
      const PrimitivePart& p = scan.parts[id];
      HypothesisBuilder b({id}, pat, rank, prior);
      b.measure("area", p.area, P.distribution("area"));
      b.measure("span", p.extents(0), P.distribution("span"));
      out.push_back(b.finish());
    }
  });
  forPatterns(call, "fin_pair", [&](const DesignPattern& pat, int rank, double prior) {
    for (size_t i = 0; i < fins.size(); ++i)
      for (size_t j = i + 1; j < fins.size(); ++j) {
        const PrimitivePart& a = scan.parts[fins[i]];
        const PrimitivePart& c = scan.parts[fins[j]];
        HypothesisBuilder b({a.id, c.id}, pat, rank, prior);
        const double ratio = std::max(a.area, c.area) / std::max(std::min(a.area, c.area), 1e-12);
        const double angle = undirectedAngle(wingNormal(a), wingNormal(c));
        b.record("size_ratio", ratio);
        b.record("normal_angle", angle);
        b.require(ratio <= pat.params.number("max_size_ratio"),
                  "areas differ by a factor " + formatSi(ratio, Dimension::kNone));
        b.require(angle <= pat.params.number("max_normal_angle"),
                  "normals " + formatSi(angle, Dimension::kAngle) + " apart");
        b.measure("area", a.area, P.distribution("area"));
        b.measure("area_2", c.area, P.distribution("area"));
        b.measure("span", a.extents(0), P.distribution("span"));
        b.measure("span_2", c.extents(0), P.distribution("span"));
        out.push_back(b.finish());
      }
  });
  return finishHypotheses(std::move(out));
}

/// Wing surfaces not among the wings nor the attachment: P (and the S other sticks) for
/// single_fin, P·(P − 1)/2 for fin_pair.
double estimateStabilizer(const RecognizerCall& call) {
  const Cue* wing = call.cues.find(cues::kWingNormal);
  const Cue* att = call.cues.find(cues::kAttachment);
  int plates = 0, sticks = 0;
  for (const PrimitivePart& p : call.scan.parts) {
    if (wing && contains(wing->parts, p.id)) continue;
    if (att && contains(att->parts, p.id)) continue;
    if (isWingSurface(p)) {
      ++plates;
    } else if (p.kind == PartKind::kStick) {
      ++sticks;
    }
  }
  double n = 0;
  if (usesRealization(call, "single_fin")) n += plates + sticks;
  if (usesRealization(call, "fin_pair")) n += choose(plates, 2);
  return n;
}

}  // namespace

RecognizerImpl stabilizerImpl() {
  return {"stabilizer", proposeStabilizer, estimateStabilizer,
          "plates, flat strips and sticks, and pairs of plates and flat strips"};
}

}  // namespace fclass
