// The depth noise of a range sensor as a function of range: one model for every test
// that asks whether a measured difference is larger than what the sensor explains.
#pragma once

#include <string>

namespace fclass {

/// Standard deviation of a range measurement along its ray: sigma(r) = base + per_m2 · r²
/// (m, r in m). The default is the Kinect / structured-light model (Khoshelham and Elberink
/// 2012: 1.5 mm at 1 m, 9 mm at 2.5 m, 2.4 cm at 4 m), the same kind the virtual scanner
/// adds (engine/scanner/sensor_model.h); laser scanners are better described with a
/// constant `base` and per_m2 = 0.
struct DepthNoise {
  double base = 0.0;       ///< m
  double per_m2 = 1.5e-3;  ///< 1/m
  /// m, at `range` m from the sensor.
  double sigma(double range) const { return base + per_m2 * range * range; }
  /// False with a one-line reason naming the field and its value.
  bool IsValid(std::string* why) const {
    if (base >= 0 && per_m2 >= 0) return true;
    if (why) *why = base < 0 ? "depth_noise.base must be >= 0" : "depth_noise.per_m2 must be >= 0";
    return false;
  }
};

}  // namespace fclass
