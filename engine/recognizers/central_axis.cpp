// central_axis (paper 4.3.1: "mainly realized by a stick, which is eventually
// deformed"; the part of a symmetric object that the other parts are attached to).
//
// Realizations: straight_stick: every proper stick; deformed_stick: every deformed
// stick with deformation ≤ max_deformation, and every plate fitted by a cylinder or cone
// at least three diameters long (a body of revolution seen from one side).
// Measured and graded: length, thickness (diameter), tilt (angle between the axis and
// up, [0, 90] deg).
// Cues read: none. Cue written: attachment (the axis part, point = its centroid,
// direction = its axis, value = its length).
#include "engine/recognizers/central_axis.h"

#include <cmath>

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
  };
  s.cues_written = {cues::kAttachment};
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
  auto grade = [&](const PrimitivePart& p, const AxisShape& a, const DesignPattern& pat, int rank,
                   double prior) {
    HypothesisBuilder b({p.id}, pat, rank, prior);
    b.record("deformation", p.deformation);
    if (pat.realization == "deformed_stick")
      b.require(p.deformation <= P.number("max_deformation"),
                "deformation " + formatSi(p.deformation, Dimension::kNone) +
                    " above max_deformation " +
                    formatSi(P.number("max_deformation"), Dimension::kNone));
    b.measure("length", a.length, P.distribution("length"));
    b.measure("thickness", a.thickness, P.distribution("thickness"));
    b.measure("tilt", tiltFromUp(a.axis), P.distribution("tilt"));
    Cue c;
    c.id = cues::kAttachment;
    c.point = p.centroid;
    c.direction = a.axis.normalized();
    c.value = a.length;
    b.addCue(c);
    out.push_back(b.finish());
  };
  for (const PrimitivePart& p : call.scan.parts) {
    const AxisShape a = axisShape(p);
    if (!a.ok) continue;
    forPatterns(
        call, a.deformed ? "deformed_stick" : "straight_stick",
        [&](const DesignPattern& pat, int rank, double prior) { grade(p, a, pat, rank, prior); });
  }
  return finishHypotheses(std::move(out));
}

/// The number of sticks (each is one axis hypothesis).
double estimateCentralAxis(const RecognizerCall& call) {
  double n = 0;
  for (const PrimitivePart& p : call.scan.parts) n += p.kind == PartKind::kStick ? 1 : 0;
  return n;
}

}  // namespace

RecognizerImpl centralAxisImpl() {
  return {"central_axis", proposeCentralAxis, estimateCentralAxis, "sticks"};
}

}  // namespace fclass
