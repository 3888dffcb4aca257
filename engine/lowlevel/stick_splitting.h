// Splitting regions made of sticks that meet at an angle (a leg flowing into the rim
// strip of the seat it holds up, flush with it: one smooth surface, two parts).
#pragma once

#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/neighbourhood.h"
#include "engine/lowlevel/normals.h"

namespace fclass {

/// Splits the regions of `label` (per scan point: a region id ≥ 0 or -1; ids need not
/// be dense) into straight sticks where they are made of several. Organized scans only
/// (else nothing changes).
///
/// Only regions with at least 2 · min_region_points points that fill at most 70% of
/// their principal rectangle (an L, a Π; not a plate or one straight stick) are
/// examined. Each of their points looks at the
/// region's points in its grid window (radius stick_split_radius, converted to pixels
/// through the normal window: NormalField::window · stick_split_radius / normal_radius,
/// at most 3 · normal_max_window): their scatter is *linear* when its largest variance
/// is at least stick_linearity times the second, with the largest variance's axis as
/// the local direction. A region whose points are at least stick_split_fraction linear
/// is cut into components of linear points whose directions differ by at most
/// stick_split_angle_deg between grid neighbours; when two or more components have
/// min_region_points points, the largest keeps the region's id, the others get new ids
/// (above every existing one) and the remaining points of the region join the nearest
/// component by a breadth-first walk inside the region. Deterministic.
void splitStickRegions(const Scan& scan, const NormalField& field, const Neighbourhood& neighbours,
                       const LowLevelOptions& options, std::vector<int>* label);

}  // namespace fclass
