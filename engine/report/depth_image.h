// Colour pictures of range images.
#pragma once

#include "engine/io/scan.h"
#include "engine/report/image.h"

namespace fclass {

/// The colour of depth fraction t in [0, 1] (clamped): near = warm yellow, through red
/// and violet, far = dark blue.
Rgb depthColor(double t);

/// A picture of organized `scan` at most `max_width` pixels wide (aspect ratio kept;
/// the full grid when max_width ≥ scan.width): each output pixel shows the nearest
/// return in its block, coloured by depth (z) between the 1st and 99th percentile of the
/// depths in the central half of the image (where the subject is), and darkened by up
/// to 40 % where the surface turns away from the sensor (normal from the grid points
/// 3 blocks to either side; 20 % where no normal can be computed); holes are black. Unorganized or
/// empty scans give a black 1×1 image.
RgbImage depthImage(const Scan& scan, int max_width);

}  // namespace fclass
