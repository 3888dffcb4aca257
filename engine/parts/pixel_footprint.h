// The surface each return of a pinhole range image stands for, for part areas.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/io/scan.h"
#include "engine/parts/space_oracle.h"

namespace fclass {

/// The footprint (m²) of each object point: local index i is scan point scan_index[i]
/// (sensor frame), local_of its inverse (-1 for points that are no object's). A pixel's
/// footprint is (z/fx)(z/fy) / cos(incidence) (the normal `normals`, its cosine at least
/// 0.25); on an organized scan each hole inside a seen surface (a return the sensor lost
/// there, see pixel_footprint.cpp) adds its footprint to its seen neighbours, so that a
/// surface's area does not shrink with the dropouts on it. `jump_base` (m) and
/// `jump_factor` (1/m) are the depth-jump threshold's (lowlevel::depthThreshold) that tells
/// one surface round a hole from an edge's shadow between two.
std::vector<double> pixelFootprints(const Scan& scan, const std::vector<Eigen::Vector3f>& normals,
                                    const PinholeIntrinsics& k, const std::vector<int>& scan_index,
                                    const std::vector<int>& local_of, double jump_base,
                                    double jump_factor);

}  // namespace fclass
