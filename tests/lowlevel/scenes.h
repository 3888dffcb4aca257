// The synthetic scenes the low-level tests share.
#pragma once

#include "tests/lowlevel/synthetic_scene.h"

namespace fclass::test {

/// A 0.2 × 0.1 × 0.2 m box on an infinite floor, seen from 1.28 m at ~35° down,
/// Kinect-like noise (σ = 1.5e-3 · z²) and 0.5 % dropouts.
inline SyntheticScene boxOnFloor() {
  SyntheticScene s;
  s.boxes.push_back({{-0.1, -0.05, 0.0}, {0.1, 0.05, 0.2}});
  s.eye = {0.0, -1.0, 0.8};
  s.target = {0.0, 0.0, 0.1};
  s.noise_k = 1.5e-3;
  s.dropout = 0.005;
  return s;
}

/// A thin plate (front face 0.3 m wide) 0.35 m in front of a wider, taller plate, both
/// standing on the floor, so the near one hides the middle of the far one.
inline SyntheticScene plateInFrontOfPlate() {
  SyntheticScene s;
  s.boxes.push_back({{-0.12, -0.30, 0.0}, {0.12, -0.29, 0.22}});  // near plate
  s.boxes.push_back({{-0.30, 0.05, 0.0}, {0.30, 0.06, 0.40}});    // far plate
  s.eye = {0.0, -1.3, 0.7};
  s.target = {0.0, 0.0, 0.15};
  s.noise_k = 1.5e-3;
  return s;
}

}  // namespace fclass::test
