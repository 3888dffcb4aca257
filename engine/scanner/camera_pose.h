// Placing the virtual sensor in the world (z up, floor z = 0).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/scanner/sensor_model.h"

namespace fclass {

/// Position and orientation of the sensor in the world frame. The columns of
/// `rotation` are the sensor axes (x right, y down, z forward) in world coordinates,
/// so world = rotation · sensor + position.
struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< metres, world frame

  Eigen::Vector3d toSensor(const Eigen::Vector3d& world) const {
    return rotation.transpose() * (world - position);
  }
  Eigen::Vector3d directionToWorld(const Eigen::Vector3d& sensor_dir) const {
    return rotation * sensor_dir;
  }
};

/// A sensor at `eye` looking at `target`, image rows pointing down the world z axis
/// (no roll). `eye` and `target` must differ and not be vertically aligned.
CameraPose lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

/// A sensor on a sphere of radius `distance_m` around `target`, at `azimuth_deg`
/// (counter-clockwise from +x about +z) and `elevation_deg` above the horizontal
/// (within ±89°), looking at `target`.
CameraPose orbitPose(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg,
                     double distance_m);

/// The orbit distance at which `box` (world frame) projects onto `fraction` of the image
/// in its tighter dimension: max(width of its projection / image width, height /
/// image height) = fraction, for a sensor aimed at the box centre. Never closer than the
/// box's bounding sphere plus the sensor's minimum range. fraction must be in (0, 1].
double fitDistance(const Eigen::AlignedBox3d& box, double azimuth_deg, double elevation_deg,
                   const SensorOptions& sensor, double fraction);

}  // namespace fclass
