#include "engine/scanner/camera_pose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fclass {

CameraPose lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right_raw = forward.cross(Eigen::Vector3d::UnitZ());
  if (!(right_raw.norm() > 1e-9)) {
    throw std::invalid_argument("lookAt: view direction is vertical or zero");
  }
  const Eigen::Vector3d right = right_raw.normalized();
  const Eigen::Vector3d down = forward.cross(right);
  CameraPose pose;
  pose.rotation.col(0) = right;
  pose.rotation.col(1) = down;
  pose.rotation.col(2) = forward;
  pose.position = eye;
  return pose;
}

CameraPose orbitPose(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg,
                     double distance_m) {
  const double az = azimuth_deg * M_PI / 180.0;
  const double el = elevation_deg * M_PI / 180.0;
  const Eigen::Vector3d offset(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
  return lookAt(target + distance_m * offset, target);
}

namespace {

// Fraction of the image spanned by the projected box corners; +inf when a corner is at
// or behind the image plane.
double spannedFraction(const Eigen::AlignedBox3d& box, const CameraPose& pose,
                       const SensorOptions& sensor) {
  Eigen::Vector2d lo(INFINITY, INFINITY);
  Eigen::Vector2d hi(-INFINITY, -INFINITY);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    const Eigen::Vector3d p = pose.toSensor(corner);
    if (p.z() <= 1e-6) return INFINITY;
    const auto px = sensor.project(p);
    if (!px) return INFINITY;
    lo = lo.cwiseMin(*px);
    hi = hi.cwiseMax(*px);
  }
  return std::max((hi.x() - lo.x()) / sensor.width, (hi.y() - lo.y()) / sensor.height);
}

}  // namespace

double fitDistance(const Eigen::AlignedBox3d& box, double azimuth_deg, double elevation_deg,
                   const SensorOptions& sensor, double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    throw std::invalid_argument("fitDistance: fraction must be in (0, 1]");
  }
  const Eigen::Vector3d target = box.center();
  const double radius = 0.5 * box.sizes().norm();
  auto span = [&](double d) {
    return spannedFraction(box, orbitPose(target, azimuth_deg, elevation_deg, d), sensor);
  };
  double near = radius + sensor.min_range_m + 1e-6;
  if (span(near) <= fraction) return near;  // cannot come closer without clipping
  double far = 2.0 * near;
  while (span(far) > fraction && far < 1e6) far *= 2.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (near + far);
    (span(mid) > fraction ? near : far) = mid;
  }
  return far;
}

}  // namespace fclass
