#include "engine/scanner/range_scanner.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "engine/core/error.h"
#include "engine/scanner/rng.h"

namespace fclass {

Scan scanScene(const RayCaster& scene, const CameraPose& pose, const SensorOptions& sensor,
               std::uint64_t seed, bool labels) {
  std::string why;
  if (!sensor.IsValid(&why)) throw InputError("sensor: " + why);
  Scan scan;
  scan.width = sensor.width;
  scan.height = sensor.height;
  const size_t n = static_cast<size_t>(sensor.width) * sensor.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  scan.points.assign(n, Eigen::Vector3f(nan, nan, nan));
  if (labels) scan.labels.assign(n, -1);
  scan.sensor_origin = Eigen::Vector3f::Zero();

  const double cos_max_incidence = std::cos(sensor.max_incidence_deg * M_PI / 180.0);
  // Enough to go past max_range_m at the image corners.
  const double max_ray = 2.0 * sensor.max_range_m + 1.0;
  Rng rng(seed);
  for (int v = 0; v < sensor.height; ++v) {
    for (int u = 0; u < sensor.width; ++u) {
      // Two draws per pixel whatever happens, so that one pixel's outcome never shifts the
      // random numbers of the next.
      const double noise = rng.normal();
      const double drop = rng.uniform01();
      const Eigen::Vector3d dir = sensor.rayDirection(u, v);
      const auto hit = scene.cast(pose.position, pose.directionToWorld(dir), max_ray);
      if (!hit) continue;
      const double depth = sensor.depthOf(dir, hit->distance);
      if (depth < sensor.min_range_m || depth > sensor.max_range_m) continue;
      const double cos_incidence = std::abs(hit->normal.dot(pose.directionToWorld(dir)));
      if (cos_incidence < cos_max_incidence) continue;
      if (drop < sensor.dropout_rate) continue;
      const double sigma = sensor.noise_sigma_m + sensor.noise_sigma_per_m2 * depth * depth;
      double measured = depth + sigma * noise;
      if (sensor.quantization_m > 0.0) {
        measured = std::round(measured / sensor.quantization_m) * sensor.quantization_m;
      }
      if (!(measured > 0.0)) continue;
      const double range = measured * hit->distance / depth;
      const Eigen::Vector3d p = dir * range;
      const size_t i = static_cast<size_t>(v) * sensor.width + u;
      scan.points[i] = p.cast<float>();
      if (labels) scan.labels[i] = hit->part;
    }
  }
  return scan;
}

bool FloorScanSetup::IsValid(std::string* why) const {
  auto fail = [&](const std::string& field, double value, const std::string& bound) {
    if (why != nullptr) {
      std::ostringstream os;
      os << field << " = " << value << " " << bound;
      *why = os.str();
    }
    return false;
  };
  std::string sensor_why;
  if (!sensor.IsValid(&sensor_why)) {
    if (why != nullptr) *why = "sensor." + sensor_why;
    return false;
  }
  if (!std::isfinite(azimuth_deg)) return fail("azimuth_deg", azimuth_deg, "must be finite");
  if (!(elevation_deg >= -89.0 && elevation_deg <= 89.0)) {
    return fail("elevation_deg", elevation_deg, "must be in [-89, 89] degrees");
  }
  if (distance_m && !(*distance_m > 0.0 && *distance_m <= sensor.max_range_m)) {
    return fail("distance_m", *distance_m, "must be in (0, sensor max_range_m] m");
  }
  if (!(fit_fraction > 0.0 && fit_fraction <= 1.0)) {
    return fail("fit_fraction", fit_fraction, "must be in (0, 1]");
  }
  return true;
}

FloorScan scanOnFloor(const TriangleMesh& mesh, const FloorScanSetup& setup,
                      const std::optional<Eigen::AlignedBox3d>& subject) {
  std::string why;
  if (!setup.IsValid(&why)) throw InputError("scan setup: " + why);
  if (mesh.empty()) throw InputError("scan: mesh has no triangles");
  const Eigen::AlignedBox3d box = subject ? *subject : mesh.bounds();
  FloorScan out;
  out.distance_m = setup.distance_m ? *setup.distance_m
                                    : fitDistance(box, setup.azimuth_deg, setup.elevation_deg,
                                                  setup.sensor, setup.fit_fraction);
  out.pose = orbitPose(box.center(), setup.azimuth_deg, setup.elevation_deg, out.distance_m);

  TriangleMesh scene = mesh;
  if (setup.floor) {
    // A square centred under the subject, large enough to fill the view up to the
    // sensor's range (a horizon the sensor cannot see past anyway).
    const double half = std::max(2.0 * out.distance_m, setup.sensor.max_range_m) + 1.0;
    const Eigen::Vector3d c(box.center().x(), box.center().y(), 0.0);
    const std::int32_t floor = scene.partId("floor");
    const int a = scene.addVertex(c + Eigen::Vector3d(-half, -half, 0));
    const int b = scene.addVertex(c + Eigen::Vector3d(half, -half, 0));
    const int d = scene.addVertex(c + Eigen::Vector3d(half, half, 0));
    const int e = scene.addVertex(c + Eigen::Vector3d(-half, half, 0));
    scene.addTriangle(a, b, d, floor);
    scene.addTriangle(a, d, e, floor);
  }
  const RayCaster caster(scene);
  out.scan = scanScene(caster, out.pose, setup.sensor, setup.seed, setup.labels);
  out.part_names = scene.part_names;
  return out;
}

}  // namespace fclass
