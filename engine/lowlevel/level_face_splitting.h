// Cutting a level face out of a region that also holds what hangs below it: a moulded
// seat flowing into its legs, a tabletop rounding into its apron, a cushion into the
// front of an upholstered base. The bend is smooth, so region growing cannot stop at it, and
// the merged part is neither the surface nor the support it holds.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/neighbourhood.h"
#include "engine/lowlevel/normals.h"

namespace fclass {

/// Splits regions of `label` (per scan point: a region id ≥ 0 or -1) into a level face
/// and the parts hanging below it. `up` is the support plane's unit normal in the
/// sensor frame. Deterministic.
///
/// A region of at least 2 · min_region_points points is examined when between
/// kMinLevelFraction and kMaxLevelFraction of its points are *level* (normal within
/// level_face_angle_deg of `up`). The level points within a height band of half-width
/// max(level_face_min_band, 2 σ) — σ the depth noise (level_face_noise) at the region's
/// mean range — around the height holding most of them form the face; its largest grid-
/// connected component must have min_region_points points. Below the face's rim (half
/// of level_face_min_drop under the band) the region's points fall into grid-connected
/// pieces; each that reaches level_face_min_drop below the band and has
/// min_region_points points becomes a region of its own (new ids above every existing
/// one). The rest (the rim, a cushion's edge, what rises above) stays with the face.
/// Nothing changes when no piece hangs that far.
void splitLevelFaces(const Scan& scan, const std::vector<float>& ranges, const NormalField& field,
                     const Neighbourhood& neighbours, const LowLevelOptions& options,
                     const Eigen::Vector3f& up, std::vector<int>* label);

}  // namespace fclass
