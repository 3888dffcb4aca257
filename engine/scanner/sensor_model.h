// Sensor models of the virtual range scanner: ray geometry, noise, dropouts.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/registry.h"

namespace fclass {

/// How pixels map to rays in the sensor frame (x right, y down, z forward).
enum class Projection {
  kPinhole,      ///< ray through ((u - cx) / fx, (v - cy) / fy, 1); depth = z
  kAngularGrid,  ///< equal angle steps in azimuth and elevation; depth = range along the ray
};

/// Every parameter of a sensor. Lengths in metres, angles in degrees, pixels for the
/// pinhole intrinsics. The depth noise standard deviation at depth d is
/// `noise_sigma_m + noise_sigma_per_m2 · d²`; noisy depths are then rounded to multiples of
/// `quantization_m` (0 = no rounding). A ray whose angle to the surface normal exceeds
/// `max_incidence_deg`, or outside [min_range_m, max_range_m], gives no return; each
/// remaining return is dropped with probability `dropout_rate`.
struct SensorOptions {
  Projection projection = Projection::kPinhole;
  int width = 640;    ///< columns
  int height = 480;   ///< rows
  double fx = 525.0;  ///< pinhole focal length, pixels
  double fy = 525.0;
  double cx = 319.5;  ///< pinhole principal point, pixels (centre of a 640-wide image)
  double cy = 239.5;
  double fov_x_deg = 40.0;  ///< angular grid: total horizontal field of view
  double fov_y_deg = 30.0;  ///< angular grid: total vertical field of view
  double noise_sigma_m = 0.0;
  double noise_sigma_per_m2 = 1.5e-3;
  double quantization_m = 1e-3;
  double max_incidence_deg = 78.0;
  double dropout_rate = 0.005;
  double min_range_m = 0.1;
  double max_range_m = 10.0;

  /// True when every field is usable; otherwise false with `*why` (if given) naming the
  /// field, its value and the bound, e.g. "width = 0 must be in [1, 16384]".
  bool IsValid(std::string* why = nullptr) const;

  /// Unit ray direction of pixel (u, v) in the sensor frame.
  Eigen::Vector3d rayDirection(int u, int v) const;
  /// Continuous pixel coordinates of sensor-frame point `p`; nullopt behind the sensor.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p) const;
  /// The measured depth of a point at range `range` along unit ray `dir` (z for a
  /// pinhole, the range for an angular grid).
  double depthOf(const Eigen::Vector3d& dir, double range) const;
  /// With every noise source, quantization and dropout switched off.
  SensorOptions noiseless() const;
};

/// Names of the SensorOptions fields settable by setSensorField, in declaration order.
std::vector<std::string> sensorFieldNames();

/// Sets field `name` of `options` from the text `value` ("projection" takes pinhole or
/// angular_grid, width/height integers, the rest numbers). Throws fclass::InputError
/// naming the field for an unknown field or an unparsable value; range checks are
/// SensorOptions::IsValid's job.
void setSensorField(SensorOptions& options, const std::string& name, const std::string& value);

/// A named sensor with its default options.
struct SensorModel {
  std::string description;
  SensorOptions options;
};

/// The built-in sensors: "kinect" (640×480 pinhole, fx = fy = 525, σ = 1.5e-3·z² m, 1 mm
/// quantization, no return past 78° incidence, 0.5 % dropouts, 0.1–10 m)
/// and "laser" (a Cyberware-like angular grid with σ = 0.2 mm).
const Registry<SensorModel>& sensorModels();

/// The options of sensor `id`; throws fclass::InputError listing the known ids otherwise.
SensorOptions sensorOptions(const std::string& id);

}  // namespace fclass
