// Clutter for the paper's clutter experiment (section 5.4): sticks around an
// object, where the sensor sees them, some leaning on the object.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "engine/scanner/camera_pose.h"
#include "engine/scanner/sensor_model.h"
#include "engine/scanner/triangle_mesh.h"

namespace fclass::synth {

struct ClutterOptions {
  int count = 0;  ///< number of sticks
  /// Distance band (m, horizontal, from the object's footprint box) the sticks stand or
  /// lie in: near enough to be in the object's crop and among its parts, far enough
  /// that the free ones are separate objects.
  double min_distance_m = 0.1;
  double max_distance_m = 0.7;
  double standing_fraction = 0.5;  ///< share of sticks standing upright (leg-like)
  double bent_fraction = 1.0 / 3;  ///< share of sticks bent along an arc by 25–70°
  /// Share of the lying sticks that lean on the object (their upper end on its surface).
  double leaning_fraction = 0.3;
  double min_gap_m = 0.02;  ///< clearance between sticks
};

/// Where the sensor will be: sticks are only placed where it sees them.
struct ClutterView {
  CameraPose pose;  ///< world frame
  SensorOptions sensor;
  double margin_px = 8;  ///< kept inside the image border
};

/// Adds `options.count` sticks to `scene`, which holds the object (world frame, on the
/// floor z = 0) and nothing else; `footprint` is the object's bounds. Kinds, drawn per
/// stick:
/// - standing (leg-like): upright rods of 1.2–2.5 cm radius and 0.25–0.6 m height, as
///   thick and tall as the legs of the furniture they stand beside;
/// - lying (pencil-like, thinner): rods of 0.6–1.5 cm radius, 0.3–0.7 m long, with one
///   end on the floor and rising at 10–35°, or leaning on the object with the upper end
///   on a surface point of it that faces outward (and the sensor, when `view` is given).
///   A stick flat on the floor would need to be thicker than the floor band the
///   segmentation removes with the ground (4 cm at 2.5 m for a Kinect) to be seen at all.
/// Sizes and distances are for furniture and shrink with smaller objects, by the
/// footprint's larger side / 0.5 m, down to 0.3 (pencils 8–21 cm long beside a 10 cm cup).
/// Every free stick stays within [min_distance_m, max_distance_m] of the footprint and
/// min_gap_m from the others; a leaning one has its foot in that band. With `view`,
/// every stick's foot and at least 60 % of its centre line project inside the image. Stick k
/// depends only on `seed`, k and the sticks before it, so the first N sticks of a larger count are
/// the same N sticks (a nested series). Parts are "stick_0", "stick_1", ... Returns the bounds of
/// all sticks (empty if none). Throws fclass::InputError when a stick finds no place after many
/// attempts.
Eigen::AlignedBox3d addClutterSticks(TriangleMesh& scene, const Eigen::AlignedBox3d& footprint,
                                     const ClutterOptions& options, std::uint64_t seed,
                                     const std::optional<ClutterView>& view = std::nullopt);

}  // namespace fclass::synth
