#include "engine/relations/supports_stably.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/parts/quadric_fit.h"
#include "engine/relations/part_geometry.h"
#include "engine/relations/stability.h"

namespace fclass {

ComponentSpec supportsStablySpec() {
  ComponentSpec s;
  s.id = "supports_stably";
  s.kind = ComponentKind::kRelation;
  s.doc = "the support holds the supported part with its centre over the support polygon";
  s.params = {
      ParamSpec::quantity("min_centre_margin", Dimension::kLength, 0.03,
                          "how far inside the polygon of three or more connection points the "
                          "supported part's centre must lie"),
      ParamSpec::number("min_support_fraction", 0.6, 0.0, 1.0,
                        "smallest fraction of the supported part's ground projection inside "
                        "the support polygon"),
      ParamSpec::quantity("max_gap", Dimension::kLength, 0.05,
                          "largest gap between the support's top and the supported part"),
      ParamSpec::quantity("max_centre_offset", Dimension::kLength, 0.05,
                          "a support meeting the part at one point (one leg) must meet it "
                          "within this horizontal distance of the part's centre"),
  };
  s.roles = {{"support", "the part that holds", false}, {"supported", "the part held up", false}};
  s.implemented = true;
  return s;
}

namespace {

/// A supported part is held at its fitted axis only if the fitted radius is at most this
/// many times its largest extent (a dome seen from the side: about 0.7-1).
constexpr double kMaxRoundRadiusRatio = 2.0;

/// The centre the support must hold: the supported parts' centroid — or, when they are
/// fitted by a sphere or by a cone or cylinder whose axis is within 30 deg of up (one
/// part: its own fit; several, such as a canopy's panels: a fit to all their points), the
/// point of the fitted axis (xy, m) when the radius is at most kMaxRoundRadiusRatio of
/// the parts' size and the axis lies over their outline (within a quarter of the fitted
/// radius). One view sees mostly the near side of a dome or a drum, so its points crowd
/// toward the sensor; its axis stays where the surface's centre is.
Eigen::Vector2d heldCentre(const SegmentedScan& scan, const std::vector<int>& supported,
                           const PartSetShape& held) {
  if (supported.empty()) return held.centroid.head<2>();
  QuadricFit q;
  double size = 0;
  if (supported.size() == 1) {
    q = scan.parts.at(supported.front()).quadric;
    size = scan.parts.at(supported.front()).extents(0);
  } else {
    std::vector<Eigen::Vector3d> pts;
    for (int id : supported)
      for (int i : scan.parts.at(id).point_indices) pts.push_back(scan.points[i]);
    q = fitBestQuadric(pts);
    size = held.extents(0);
  }
  const bool round = q.type == QuadricType::kSphere ||
                     ((q.type == QuadricType::kCone || q.type == QuadricType::kCylinder) &&
                      std::abs(q.axis.normalized().z()) >= std::cos(M_PI / 6));
  // A dome or a drum is about as wide as its radius; a nearly flat plate's huge fitted
  // sphere (up to 8 extents, quadric_fit.h) says nothing about where its centre is.
  if (!round || !(q.radius <= kMaxRoundRadiusRatio * size)) return held.centroid.head<2>();
  const Eigen::Vector2d axis = q.center.head<2>();
  // The seen outline of a dome seen from the side ends about at its apex: a quarter of
  // the radius beyond it is still over the part.
  return insideConvex(convexHull(groundProjection(scan, supported)), axis, 0.25 * q.radius)
             ? axis
             : held.centroid.head<2>();
}

/// The two stability tests of stability.h on the support's connection points and
/// footprint (supportGeometry; the connection points are the support's hypothesis's
/// contacts when it published them, RelationCall::role_contacts, and its footprint grows
/// by the unseen base it published, RelationCall::role_footprints) against the supported
/// part's centre (heldCentre) and ground projection; first, the support's top must come within
/// max_gap of the supported part. Grade: 0.5 + 0.5 × the support fraction; value: the support
/// fraction.
RelationResult evaluateSupportsStably(const RelationCall& c) {
  const std::vector<int>& support = c.roles.at(0);
  const std::vector<int>& supported = c.roles.at(1);
  SupportGeometry g = supportGeometry(c.scan, support);
  if (!c.role_contacts.empty() && !c.role_contacts[0].empty()) {
    // The support's own hypothesis knows where it meets the part (legs the sensor
    // could not see included): those are the connection points.
    g.tops = c.role_contacts[0];
    g.connections.clear();
    for (const Eigen::Vector3d& t : g.tops) {
      g.connections.push_back(t.head<2>());
      g.footprint.push_back(t.head<2>());
    }
  }
  if (!c.role_footprints.empty())
    for (const Eigen::Vector3d& f : c.role_footprints[0]) g.footprint.push_back(f.head<2>());
  double gap = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& t : g.tops)
    gap = std::min(gap, distanceToParts(c.scan, t, supported));
  char buf[160];
  if (!(gap <= c.params.number("max_gap"))) {
    std::snprintf(buf, sizeof buf,
                  "the support's top is %.3f m from the supported part (at most %.3f m)", gap,
                  c.params.number("max_gap"));
    return fails(0, buf);
  }
  const PartSetShape held = describeParts(c.scan, supported);
  const StabilityResult r =
      assessStability(g.connections, g.footprint, heldCentre(c.scan, supported, held),
                      groundProjection(c.scan, supported), c.params.number("max_centre_offset"),
                      c.params.number("min_support_fraction"));
  if (!r.stable) return fails(r.support_fraction, r.reason);
  const double margin = c.params.number("min_centre_margin");
  if (g.connections.size() >= 3 && r.centre_margin < margin) {
    std::snprintf(buf, sizeof buf,
                  "the supported centre lies %.1f cm inside the connection polygon (at least %.1f "
                  "cm)",
                  100 * r.centre_margin, 100 * margin);
    return fails(r.support_fraction, buf);
  }
  std::snprintf(buf, sizeof buf, "%.0f%% of the projection inside the support polygon",
                100 * r.support_fraction);
  return holds(0.5 + 0.5 * r.support_fraction, r.support_fraction, buf);
}
}  // namespace

RelationImpl supportsStablyImpl() { return {"supports_stably", evaluateSupportsStably}; }

}  // namespace fclass
