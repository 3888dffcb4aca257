// wing (paper 4.3.1: "wings are realized by plates").
//
// Realization single_plate: every plate or flat strip passing wingObstacle (deformation,
// attachment).
// Measured and graded: span (the plate's longer side), chord (shorter side), area.
// Cue read: attachment (the wing must touch it). Cues written: none.
#include "engine/recognizers/wing.h"

#include <algorithm>
#include <cmath>

#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"
#include "engine/relations/connected.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec wingSpec() {
  ComponentSpec s;
  s.id = "wing";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a plate attached to a central part";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("span", Dimension::kLength, "longer side of the plate",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("chord", Dimension::kLength, "shorter side of the plate",
                              Distribution::uniform(0.0, 1e3, Dimension::kLength)),
      ParamSpec::distribution("area", Dimension::kArea, "visible area",
                              Distribution::uniform(0.0, 1e3, Dimension::kArea)),
      ParamSpec::number("max_deformation", 0.1, 0.0, 1.0, "largest bending level allowed"),
      ParamSpec::quantity("max_attachment_gap", Dimension::kLength, 0.03,
                          "largest gap to the attachment part"),
  };
  s.realizations = {{"single_plate", "one plate", {}}};
  s.cues_read = {cues::kAttachment};
  s.implemented = true;
  return s;
}

namespace {
/// Flat strips (isWingSurface): width at least this many times the thickness...
constexpr double kWingStripFlatness = 2.0;
/// ... and at least this fraction of the strip's rectangle filled.
constexpr double kWingStripMinFill = 0.3;
}  // namespace

namespace {
/// Most points of a part compared for the closest pair (an even stride over them).
constexpr size_t kMaxGapPoints = 400;
}  // namespace

bool joinedUnderBand(const SegmentedScan& scan, const PrimitivePart& p,
                     const std::vector<int>& attachment, double max_gap) {
  const auto low = [&](const Eigen::Vector3d& q) {
    return q.z() <= scan.removedHeightAt(q) + max_gap;
  };
  std::vector<Eigen::Vector3d> mine, theirs;
  const auto sample = [&](const PrimitivePart& part, std::vector<Eigen::Vector3d>& out) {
    const size_t stride = std::max<size_t>(1, part.point_indices.size() / kMaxGapPoints);
    for (size_t k = 0; k < part.point_indices.size(); k += stride) {
      const Eigen::Vector3d& q = scan.points[part.point_indices[k]];
      if (low(q)) out.push_back(q);
    }
  };
  sample(p, mine);
  for (int id : attachment) sample(scan.parts[id], theirs);
  double best = INFINITY;
  for (const Eigen::Vector3d& a : mine)
    for (const Eigen::Vector3d& b : theirs) best = std::min(best, (a - b).squaredNorm());
  return std::sqrt(best) <= p.extents(0);
}

bool isWingSurface(const PrimitivePart& p) {
  // A strip the segmentation calls bent (a nacelle under it, a dihedral, a wingtip
  // curving up) is a wing's surface all the same when it is flat across: its bending
  // is then for wingObstacle's max_deformation to bound.
  return p.kind == PartKind::kPlate || isFlatAcross(p, kWingStripFlatness, kWingStripMinFill);
}

Eigen::Vector3d wingNormal(const PrimitivePart& p) {
  return p.kind == PartKind::kPlate ? p.direction : Eigen::Vector3d(p.axes.col(2));
}

std::string wingObstacle(const SegmentedScan& scan, const PrimitivePart& p,
                         const std::vector<int>& attachment, double max_deformation, double max_gap,
                         bool any_stick) {
  if (!isWingSurface(p) && !(any_stick && p.kind == PartKind::kStick))
    return any_stick ? "not a plate or a stick" : "not a plate or a flat strip";
  if (p.deformation > max_deformation)
    return "deformation " + formatSi(p.deformation, Dimension::kNone) + " above max_deformation " +
           formatSi(max_deformation, Dimension::kNone);
  if (contains(attachment, p.id)) return "part of the attachment";
  if (!attachment.empty()) {
    const RelationResult r = connectedSets(scan, {p.id}, attachment, max_gap, true);
    if (!r.holds && !joinedUnderBand(scan, p, attachment, max_gap))
      return "not connected to the attachment " + idList(attachment) + ": " + r.reason;
  }
  return {};
}

namespace {

std::vector<Hypothesis> proposeWing(const RecognizerCall& call) {
  const ParamSet& P = call.params;
  const Cue* att = call.cues.find(cues::kAttachment);
  const std::vector<int> attachment = att ? att->parts : std::vector<int>{};
  std::vector<Hypothesis> out;
  forPatterns(call, "single_plate", [&](const DesignPattern& pat, int rank, double prior) {
    for (const PrimitivePart& p : call.scan.parts) {
      if (!isWingSurface(p) || contains(attachment, p.id)) continue;
      HypothesisBuilder b({p.id}, pat, rank, prior);
      const std::string why = wingObstacle(call.scan, p, attachment, P.number("max_deformation"),
                                           P.number("max_attachment_gap"));
      b.require(why.empty(), why);
      b.measure("span", p.extents(0), P.distribution("span"));
      b.measure("chord", p.extents(1), P.distribution("chord"));
      b.measure("area", p.area, P.distribution("area"));
      out.push_back(b.finish());
    }
  });
  return finishHypotheses(std::move(out));
}

/// Wing surfaces (with an attachment cue: those recorded as adjacent to it).
double estimateWing(const RecognizerCall& call) {
  const Cue* att = call.cues.find(cues::kAttachment);
  double n = 0;
  for (const PrimitivePart& p : call.scan.parts) {
    if (!isWingSurface(p)) continue;
    if (att) {
      bool near = false;
      for (int a : att->parts)
        if (const PartRelation* r = call.scan.relation(a, p.id))
          near |= r->connection != Connection::kDisconnected;
      if (!near) continue;
    }
    n += 1;
  }
  return n;
}

}  // namespace

RecognizerImpl wingImpl() { return {"wing", proposeWing, estimateWing, "plates"}; }

}  // namespace fclass
