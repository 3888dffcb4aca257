#include "engine/relations/room_for_sitter.h"

#include <algorithm>
#include <cmath>

#include "engine/relations/free_space.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec roomForSitterSpec() {
  ComponentSpec s;
  s.id = "room_for_sitter";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "the seat, its back and its support leave room for a sitter's body and legs";
  s.params = {
      ParamSpec::quantity("body_clearance", Dimension::kLength, 0.3,
                          "free height needed above the seat, in front of the back"),
      ParamSpec::quantity("leg_room", Dimension::kLength, 0.25,
                          "free depth needed below the seat's front edge for the legs"),
      ParamSpec::quantity("sitter_width", Dimension::kLength, 0.45,
                          "widest room one sitter needs across the seat: seated hip breadth, "
                          "95th percentile of adults about 0.43 m (ISO 7250 / ANSUR II)"),
      ParamSpec::quantity("sitter_depth", Dimension::kLength, 0.45,
                          "deepest room one sitter needs from the back forward: "
                          "buttock-popliteal length, 95th percentile about 0.5 m, less the "
                          "front edge the thighs leave"),
      ParamSpec::number("max_occupied_fraction", 0.02, 0.0, 1.0,
                        "largest fraction of each tested volume's cross-section (columns along "
                        "up) that scan points may block; for the room above the seat, of its "
                        "core (core_fraction of it across and deep)"),
      ParamSpec::number("core_fraction", 0.6, 0.1, 1.0,
                        "side of the core of the room above the seat, as a fraction of the "
                        "room's: where the sitter's hips and thighs are"),
      ParamSpec::number("max_edge_occupied_fraction", 0.15, 0.0, 1.0,
                        "largest fraction of the whole room above the seat that scan points "
                        "may block: arms beside it, a back's lower rail behind it, the seat's "
                        "noise at its borders (an arm 5 cm inside a 0.45 m room blocks 11%)"),
  };
  s.roles = {{"seat", "the sitting surface", false},
             {"back", "the back support", true},
             {"support", "the support to ground", true}};
  s.implemented = true;
  return s;
}

namespace {
/// Body volume: the box over the seat's rectangle (80% of it) from 2 cm above the seat
/// to body_clearance; with a back, the box is moved away from the back by 15% of the
/// seat's depth and shortened as much. It is one sitter's room, at most sitter_width
/// across and sitter_depth deep (without a back: sitter_width both ways), about its
/// centre: the arms beside an upholstered seat and the other places of a long seat
/// are not where that sitter sits. Leg room (only with a back, which defines the
/// front): a box in front of the front edge, leg_room deep, 60% of the seat's width
/// wide, from 10 cm above the ground to 5 cm under the seat. The body volume's core
/// (core_fraction of it across and deep) and the leg room fail when scan points block
/// more than max_occupied_fraction of their columns (along up), the whole body volume
/// when they block more than max_edge_occupied_fraction; grade: the product of the whole
/// body volume's and the leg room's clearanceGrades; value: the larger blocked fraction
/// of the core and the leg room.
RelationResult evaluateRoomForSitter(const RelationCall& c) {
  const PartSetShape seat = describeParts(c.scan, c.roles.at(0));
  const bool has_back = c.roles.size() > 1 && !c.roles[1].empty();
  const double max_occ = c.params.number("max_occupied_fraction");
  const double body = c.params.number("body_clearance");
  Box box = boxAboveSurface(seat, body, 0.02, 0.8);
  Eigen::Vector3d front = Eigen::Vector3d::Zero();  // horizontal unit vector away from the back
  if (has_back) {
    const PartSetShape back = describeParts(c.scan, c.roles[1]);
    Eigen::Vector3d d = seat.centroid - back.centroid;
    d.z() = 0;
    if (d.norm() > 1e-6) {
      front = d.normalized();
      // shorten along the box axis closest to `front`, moving it forward
      const int k =
          std::abs(box.axes.col(0).dot(front)) >= std::abs(box.axes.col(1).dot(front)) ? 0 : 1;
      const double cut = 0.15 * box.extents(k) / 0.8;
      box.extents(k) = std::max(box.extents(k) - cut, 0.01);
      box.center += (box.axes.col(k).dot(front) >= 0 ? 1.0 : -1.0) * box.axes.col(k) * (cut / 2);
    }
  }
  {
    // one sitter's room: `front` (when known) picks the depth axis
    int depth_axis = -1;
    if (front.norm() > 0)
      depth_axis =
          std::abs(box.axes.col(0).dot(front)) >= std::abs(box.axes.col(1).dot(front)) ? 0 : 1;
    for (int k = 0; k < 2; ++k)
      box.extents(k) = std::min(box.extents(k),
                                c.params.number(k == depth_axis ? "sitter_depth" : "sitter_width"));
  }
  // The sitter's hips and thighs fill the core of that room; its edge strips hold what
  // stands beside and behind a sitter (arms, a back's lower rail) and the seat's own
  // noise at its borders, and only a looser bound applies there.
  Box core = box;
  for (int k = 0; k < 2; ++k) core.extents(k) *= c.params.number("core_fraction");
  const double step = std::max(0.01, body / 15);
  const VolumeCensus centre = censusBox(c.scan, c.space, core, step);
  const double g_core = clearanceGrade(centre, max_occ);
  if (g_core <= 0)
    return fails(centre.blockedFraction(), "no room above the seat: " + describeCensus(centre));
  const VolumeCensus above = censusBox(c.scan, c.space, box, step);
  const double g_body = clearanceGrade(above, c.params.number("max_edge_occupied_fraction"));
  if (g_body <= 0)
    return fails(above.blockedFraction(),
                 "no room beside the sitter above the seat: " + describeCensus(above));
  // the whole room's unseen share grades it (the core's is a part of it)
  double grade = g_body, worst = centre.blockedFraction();
  if (front.norm() > 0) {
    const double seat_bottom = seat.min_z;
    const double lo = 0.10, hi = seat_bottom - 0.05;
    if (hi - lo > 0.05) {
      // the seat's half depth along `front`
      double half = 0;
      for (int k = 0; k < 2; ++k)
        half += 0.5 * seat.extents(k) * std::abs(seat.axes.col(k).dot(front));
      const double depth = c.params.number("leg_room");
      Box legs;
      const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(front);
      legs.axes.col(0) = front;
      legs.axes.col(1) = side;
      legs.axes.col(2) = Eigen::Vector3d::UnitZ();
      double width = 0;
      for (int k = 0; k < 2; ++k) width += seat.extents(k) * std::abs(seat.axes.col(k).dot(side));
      legs.extents = Eigen::Vector3d(depth, 0.6 * width, hi - lo);
      legs.center = Eigen::Vector3d(seat.centroid.x(), seat.centroid.y(), (lo + hi) / 2) +
                    front * (half + 0.02 + depth / 2);
      const VolumeCensus below = censusBox(c.scan, c.space, legs, std::max(0.01, depth / 12));
      const double g_legs = clearanceGrade(below, max_occ);
      if (g_legs <= 0)
        return fails(below.blockedFraction(),
                     "no leg room in front of the seat: " + describeCensus(below));
      grade *= g_legs;
      worst = std::max(worst, below.blockedFraction());
    }
  }
  return holds(grade, worst, "room above the seat: " + describeCensus(above));
}
}  // namespace

RelationImpl roomForSitterImpl() { return {"room_for_sitter", evaluateRoomForSitter}; }

}  // namespace fclass
