// Clutter for the paper's clutter experiment: sticks lying on the floor around an object.
#pragma once

#include <Eigen/Geometry>

#include "engine/scanner/rng.h"
#include "engine/scanner/triangle_mesh.h"

namespace fclass::synth {

struct ClutterOptions {
  int count = 0;                   ///< number of sticks
  double deformed_fraction = 0.5;  ///< share of sticks bent along an arc
  double min_gap_m = 0.02;         ///< clearance to the object's footprint and between sticks
  /// Width of the band they lie in; 0: half the object's larger footprint side, clamped
  /// to [0.08, 0.4] m, but at least 0.04·sqrt(count) m.
  double ring_m = 0.0;
};

/// Adds `options.count` sticks — pencil-sized (0.13–0.19 m long, 3.5 mm radius, six
/// sides) or chalk-sized (0.06–0.09 m, 5 mm) with equal odds, straight or bent by
/// 25–70° — lying on the floor (z = 0) in a band around `footprint` (the object's
/// world bounds). No stick comes within min_gap_m of the footprint box or of another
/// stick, so none touches the object. Parts are "stick_0", "stick_1", ... Returns the
/// bounds of all sticks (empty if none). Throws fclass::InputError when the sticks do not
/// fit after many attempts.
Eigen::AlignedBox3d addClutterSticks(TriangleMesh& scene, const Eigen::AlignedBox3d& footprint,
                                     const ClutterOptions& options, Rng& rng);

}  // namespace fclass::synth
