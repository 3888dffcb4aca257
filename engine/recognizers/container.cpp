// container (paper 4.2, 4.3.1: "a cylindrical part or a combination of two deformed
// plates, one of which is convex and satisfies an occlusion relation with the other,
// which is concave").
//
// Hypotheses come from the mid level's containers (SegmentedScan::containers): one with
// a single part is a cylindrical_part, one with an outer and an inner plate a
// convex_concave_pair. Parts fitted by a cylinder or cone that are in no container are
// cylindrical_part hypotheses too; the mid level found no opening for them.
// Hard test: with require_aperture, a container whose aperture was not found (a closed
// top, or an opening the sensor did not see) is rejected.
// Measured and graded: height (along the axis), diameter (2 × outer radius), capacity
// (estimated inner volume), and when the aperture is found aperture_diameter and
// aperture_tilt (angle between the opening's outward normal and up; 0 = open upward).
// Cues read: none. Cue written: attachment (the container's parts, point = aperture
// centre, direction = aperture normal, value = outer radius).
#include "engine/recognizers/container.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/parts/blobs.h"
#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/recognizer_common.h"

namespace fclass {

ComponentSpec containerSpec() {
  ComponentSpec s;
  s.id = "container";
  s.kind = ComponentKind::kRecognizer;
  s.doc = "a concavity with an aperture that can hold contents";
  s.cost = 1.0;
  s.params = {
      ParamSpec::distribution("height", Dimension::kLength, "extent along the container axis",
                              Distribution::uniform(0.0, 10.0, Dimension::kLength)),
      ParamSpec::distribution("diameter", Dimension::kLength, "outer diameter (or width)",
                              Distribution::uniform(0.0, 10.0, Dimension::kLength)),
      ParamSpec::distribution("capacity", Dimension::kVolume, "estimated inner volume",
                              Distribution::uniform(0.0, 1e3, Dimension::kVolume)),
      ParamSpec::distribution("aperture_diameter", Dimension::kLength,
                              "diameter of the fitted aperture curve",
                              Distribution::uniform(0.0, 10.0, Dimension::kLength)),
      ParamSpec::distribution("aperture_tilt", Dimension::kAngle,
                              "angle between the aperture's outward normal and up (0 = opening "
                              "upward)",
                              Distribution::gaussian(0.0, 0.35, Dimension::kAngle)),
      ParamSpec::boolean("require_aperture", true,
                         "reject containers whose opening is not seen (a closed top)"),
  };
  s.realizations = {
      {"cylindrical_part", "one part fitted by a cylinder (or cone) with an open end", {}},
      {"convex_concave_pair",
       "a convex outer and a concave inner deformed plate in occlusion (paper 4.2)",
       {}},
      {"closed_body",
       "a closed volume (a blob, or one convex deformed face of it) with no opening seen",
       {}},
  };
  s.cues_written = {cues::kAttachment};
  s.implemented = true;
  return s;
}

namespace {

Hypothesis gradeContainer(const RecognizerCall& call, const Container& c, const DesignPattern& pat,
                          int rank, double prior) {
  const ParamSet& P = call.params;
  HypothesisBuilder b(c.parts, pat, rank, prior);
  if (P.boolean("require_aperture") &&
      !b.require(c.aperture_found, "no aperture: the opening is closed or was not seen"))
    return b.finish();
  b.measure("height", c.height, P.distribution("height"));
  b.measure("diameter", 2 * c.outer_radius, P.distribution("diameter"));
  if (c.capacity > 0 || P.boolean("require_aperture"))
    b.measure("capacity", c.capacity, P.distribution("capacity"));
  if (c.aperture_found) {
    b.measure("aperture_diameter", 2 * c.aperture_radius, P.distribution("aperture_diameter"));
    const double tilt = std::acos(std::clamp(c.aperture_normal.normalized().z(), -1.0, 1.0));
    b.measure("aperture_tilt", tilt, P.distribution("aperture_tilt"));
  }
  Cue att;
  att.id = cues::kAttachment;
  att.point = c.aperture_center;
  att.direction = c.aperture_normal;
  att.value = c.outer_radius;
  b.addCue(att);
  return b.finish();
}

/// A container made of one cylindrical part the mid level did not group (no opening).
Container fromCylinder(const SegmentedScan& scan, const PrimitivePart& p) {
  Container c;
  c.parts = {p.id};
  const Eigen::Vector3d axis = p.quadric.axis.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i : p.point_indices) {
    const double s = (scan.points[i] - p.quadric.center).dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  c.height = p.point_indices.empty() ? p.extents(0) : hi - lo;
  c.outer_radius = p.quadric.radius;
  c.capacity = M_PI * c.outer_radius * c.outer_radius * c.height;
  c.aperture_found = false;
  return c;
}

/// A closed body made of `parts` (see the header comment): the aperture fields hold the
/// centre of its top (cue point) and up (cue direction).
Container fromClosedBody(const SegmentedScan& scan, const std::vector<int>& parts) {
  Container c;
  c.parts = parts;
  std::vector<int> idx;
  for (int id : parts)
    idx.insert(idx.end(), scan.parts[id].point_indices.begin(), scan.parts[id].point_indices.end());
  const Eigen::Vector3d e = uprightExtents(scan.points, idx);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double top = 0;
  for (int i : idx) {
    mean += scan.points[i];
    top = std::max(top, scan.points[i].z());
  }
  if (!idx.empty()) mean /= static_cast<double>(idx.size());
  c.height = top;
  c.outer_radius = 0.5 * e.x();
  c.capacity = e.x() * e.y() * top;
  c.aperture_found = false;
  c.aperture_center = Eigen::Vector3d(mean.x(), mean.y(), top);
  c.aperture_normal = Eigen::Vector3d::UnitZ();
  return c;
}

/// The closed bodies of `scan` (see the header comment), by their parts.
std::vector<std::vector<int>> closedBodies(const SegmentedScan& scan) {
  std::vector<std::vector<int>> out;
  std::vector<char> grouped(scan.parts.size(), 0);
  for (const Container& c : scan.containers)
    for (int id : c.parts) grouped.at(id) = 1;
  for (const Blob& blob : scan.blobs) {
    out.push_back(blob.parts);
    for (int id : blob.parts) grouped.at(id) = 1;
  }
  for (const PrimitivePart& p : scan.parts)
    if (!grouped[p.id] && p.kind == PartKind::kPlate && p.deformed && p.convexity > 0)
      out.push_back({p.id});
  return out;
}

std::vector<Hypothesis> proposeContainer(const RecognizerCall& call) {
  const SegmentedScan& scan = call.scan;
  std::vector<Hypothesis> out;
  std::vector<char> used(scan.parts.size(), 0);
  for (const Container& c : scan.containers) {
    for (int id : c.parts) used.at(id) = 1;
    const char* realization = c.parts.size() == 1 ? "cylindrical_part" : "convex_concave_pair";
    forPatterns(call, realization, [&](const DesignPattern& pat, int rank, double prior) {
      out.push_back(gradeContainer(call, c, pat, rank, prior));
    });
  }
  for (const PrimitivePart& p : scan.parts) {
    if (used[p.id]) continue;
    if (p.quadric.type != QuadricType::kCylinder && p.quadric.type != QuadricType::kCone) continue;
    if (!(p.quadric.radius > 0)) continue;
    const Container c = fromCylinder(scan, p);
    forPatterns(call, "cylindrical_part", [&](const DesignPattern& pat, int rank, double prior) {
      out.push_back(gradeContainer(call, c, pat, rank, prior));
    });
  }
  if (!call.params.boolean("require_aperture") && usesRealization(call, "closed_body"))
    for (const std::vector<int>& parts : closedBodies(scan)) {
      const Container c = fromClosedBody(scan, parts);
      forPatterns(call, "closed_body", [&](const DesignPattern& pat, int rank, double prior) {
        out.push_back(gradeContainer(call, c, pat, rank, prior));
      });
    }
  return finishHypotheses(std::move(out));
}

/// Mid-level containers (those with an aperture when it is required) plus, without
/// require_aperture, the ungrouped cylindrical parts.
double estimateContainer(const RecognizerCall& call) {
  const bool need = call.params.boolean("require_aperture");
  double n = 0;
  std::vector<char> used(call.scan.parts.size(), 0);
  for (const Container& c : call.scan.containers) {
    for (int id : c.parts) used.at(id) = 1;
    n += (!need || c.aperture_found) ? 1 : 0;
  }
  if (!need)
    for (const PrimitivePart& p : call.scan.parts)
      if (!used[p.id] &&
          (p.quadric.type == QuadricType::kCylinder || p.quadric.type == QuadricType::kCone))
        n += 1;
  if (!need && usesRealization(call, "closed_body")) n += double(closedBodies(call.scan).size());
  return n;
}

}  // namespace

RecognizerImpl containerImpl() {
  return {"container", proposeContainer, estimateContainer,
          "containers the segmentation found (with a seen aperture where one is required), and "
          "cylindrical or conical parts"};
}

}  // namespace fclass
