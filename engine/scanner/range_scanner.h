// The virtual range scanner: one ray per pixel from a posed sensor into a mesh.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/scan.h"
#include "engine/scanner/camera_pose.h"
#include "engine/scanner/ray_caster.h"
#include "engine/scanner/sensor_model.h"
#include "engine/scanner/triangle_mesh.h"

namespace fclass {

/// Scans `scene` from `pose` with `sensor` (which must be valid). The result is an
/// organized sensor.width × sensor.height Scan in the sensor frame (metres, origin at the
/// sensor, so sensor_origin = 0), NaN where there is no return; with `labels`, one label
/// per point: the part id of the triangle hit, -1 for holes. Noise and dropouts come from
/// Rng(seed) in pixel order, so a seed gives the same scan on every machine.
Scan scanScene(const RayCaster& scene, const CameraPose& pose, const SensorOptions& sensor,
               std::uint64_t seed, bool labels);

/// How to scan an object standing on the floor.
struct FloorScanSetup {
  SensorOptions sensor;              ///< the sensor (defaults: Kinect)
  double azimuth_deg = 30.0;         ///< counter-clockwise from +x about +z
  double elevation_deg = 30.0;       ///< above the horizontal, within [-89, 89]
  std::optional<double> distance_m;  ///< orbit radius; when unset, fit_fraction decides
  double fit_fraction = 0.5;         ///< share of the image the subject spans, (0, 1]
  std::uint64_t seed = 0;
  bool labels = false;
  bool floor = true;  ///< add the floor plane z = 0 (part "floor")

  /// Checks the sensor and the placement; messages name the field, value and bound.
  bool IsValid(std::string* why = nullptr) const;
};

/// A scan of a mesh on the floor, with what is needed to interpret it.
struct FloorScan {
  Scan scan;
  std::vector<std::string> part_names;  ///< label -> part name (the floor is last)
  CameraPose pose;                      ///< sensor pose in the world frame
  double distance_m = 0.0;              ///< orbit radius used
};

/// Scans `mesh` (world frame, standing on z = 0) from an orbit around the centre of
/// `subject` (default: the whole mesh's bounds), adding a floor square that fills the
/// view. Throws fclass::InputError when `setup` is invalid.
FloorScan scanOnFloor(const TriangleMesh& mesh, const FloorScanSetup& setup,
                      const std::optional<Eigen::AlignedBox3d>& subject = std::nullopt);

}  // namespace fclass
