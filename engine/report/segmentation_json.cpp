#include "engine/report/segmentation_json.h"

#include <cmath>

namespace fclass {
namespace {

double r6(double x) {
  if (!std::isfinite(x)) return 0;
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;  // no "-0.0"
}
nlohmann::json vec(const Eigen::Vector3d& v) { return {r6(v.x()), r6(v.y()), r6(v.z())}; }
double deg(double rad) { return r6(rad * 180 / M_PI); }

nlohmann::json quadricToJson(const QuadricFit& q) {
  nlohmann::json j = {{"type", quadricTypeName(q.type)},
                      {"residual_rms", r6(q.residual_rms)},
                      {"score", r6(q.score)}};
  switch (q.type) {
    case QuadricType::kPlane:
      j["point"] = vec(q.center);
      j["normal"] = vec(q.axis);
      break;
    case QuadricType::kCylinder:
      j["center"] = vec(q.center);
      j["axis"] = vec(q.axis);
      j["radius"] = r6(q.radius);
      break;
    case QuadricType::kCone:
      j["center"] = vec(q.center);
      j["axis"] = vec(q.axis);
      j["radius"] = r6(q.radius);
      j["half_angle"] = r6(q.half_angle);
      j["half_angle_deg"] = deg(q.half_angle);
      break;
    case QuadricType::kSphere:
      j["center"] = vec(q.center);
      j["radius"] = r6(q.radius);
      break;
    case QuadricType::kEllipsoid:
      j["center"] = vec(q.center);
      j["semi_axes"] = vec(q.semi_axes);
      j["axes"] = {vec(q.rotation.col(0)), vec(q.rotation.col(1)), vec(q.rotation.col(2))};
      break;
    case QuadricType::kNone:
      break;
  }
  return j;
}

}  // namespace

nlohmann::json partToJson(const PrimitivePart& p, int cluster) {
  nlohmann::json rep = nlohmann::json::array();
  for (const auto& q : p.representative_points) rep.push_back(vec(q));
  const bool stick = p.kind == PartKind::kStick;
  return {
      {"id", p.id},
      {"kind", partKindName(p.kind)},
      {"deformed", p.deformed},
      {"label", std::string(stick ? (p.deformed ? "B" : "S") : (p.deformed ? "D" : "P")) +
                    std::to_string(p.id)},
      {"points", p.point_indices.size()},
      {"cluster", cluster},
      {"centroid", vec(p.centroid)},
      {"box_center", vec(p.box_center)},
      {"axes", {vec(p.axes.col(0)), vec(p.axes.col(1)), vec(p.axes.col(2))}},
      {"extents", vec(p.extents)},
      {"direction", vec(p.direction)},
      {"tilt_deg", deg(std::acos(std::min(1.0, std::abs(p.direction.z()))))},
      {"length", r6(p.length)},
      {"thickness", r6(p.thickness)},
      {"area", r6(p.area)},
      {"elongation", r6(p.elongation)},
      {"deformation", r6(p.deformation)},
      {"roughness", r6(p.roughness)},
      {"convexity", p.convexity},
      {"min_z", r6(p.min_z)},
      {"max_z", r6(p.max_z)},
      {"quadric", quadricToJson(p.quadric)},
      {"representative_points", rep},
  };
}

nlohmann::json segmentationToJson(const SegmentedScan& s) {
  nlohmann::json j;
  j["scan"] = s.source;
  j["ground"] = {{"found", s.ground.found},
                 {"normal_sensor", vec(s.ground.normal_sensor)},
                 {"offset_sensor", r6(s.ground.offset_sensor)},
                 {"rms", r6(s.ground.rms)},
                 {"inliers", s.ground.inliers}};
  nlohmann::json T = nlohmann::json::array();
  const Eigen::Matrix4d M = s.sensor_to_object.matrix();
  for (int r = 0; r < 4; ++r) T.push_back({r6(M(r, 0)), r6(M(r, 1)), r6(M(r, 2)), r6(M(r, 3))});
  j["frame"] = {{"sensor_origin", vec(s.sensor_origin)}, {"sensor_to_object", T}};
  std::vector<int> cluster_points(s.cluster_count, 0);
  for (int c : s.point_cluster)
    if (c >= 0 && c < s.cluster_count) ++cluster_points[c];
  j["clusters"] = cluster_points;
  j["isolation"] = {{"parted_at_seams", s.clusters_parted},
                    {"joined_across_occluders", s.clusters_joined}};
  j["grid"] = {{"width", s.grid_width}, {"height", s.grid_height}, {"stride", s.stride}};
  j["points"] = s.points.size();
  nlohmann::json prims = nlohmann::json::array();
  for (size_t i = 0; i < s.parts.size(); ++i)
    prims.push_back(partToJson(s.parts[i], i < s.part_cluster.size() ? s.part_cluster[i] : 0));
  j["primitives"] = prims;
  nlohmann::json rel = nlohmann::json::array();
  for (const PartRelation& r : s.relations)
    rel.push_back({{"a", r.a},
                   {"b", r.b},
                   {"connection", connectionName(r.connection)},
                   {"angle", r6(r.angle)},
                   {"angle_deg", deg(r.angle)},
                   {"min_distance", r6(r.min_distance)},
                   {"contact", vec(r.contact)},
                   {"boundary_length", r.boundary_length}});
  j["relations"] = rel;
  nlohmann::json blobs = nlohmann::json::array();
  for (const Blob& b : s.blobs)
    blobs.push_back({{"id", b.id},
                     {"parts", b.parts},
                     {"centroid", vec(b.centroid)},
                     {"extents", vec(b.extents)},
                     {"min_z", r6(b.min_z)},
                     {"max_z", r6(b.max_z)}});
  j["blobs"] = blobs;
  nlohmann::json cont = nlohmann::json::array();
  for (const Container& c : s.containers)
    cont.push_back({{"id", c.id},
                    {"parts", c.parts},
                    {"aperture_found", c.aperture_found},
                    {"aperture_center", vec(c.aperture_center)},
                    {"aperture_normal", vec(c.aperture_normal)},
                    {"aperture_radius", r6(c.aperture_radius)},
                    {"height", r6(c.height)},
                    {"outer_radius", r6(c.outer_radius)},
                    {"capacity", r6(c.capacity)}});
  j["containers"] = cont;
  j["timing_ms"] = {{"ground", r6(s.timing.ground)},
                    {"lowlevel", r6(s.timing.lowlevel)},
                    {"parts", r6(s.timing.parts)},
                    {"midlevel", r6(s.timing.midlevel)},
                    {"segment", r6(s.timing.total)}};
  return j;
}

}  // namespace fclass
