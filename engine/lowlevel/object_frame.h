// The object frame: origin on the support plane under the object, +z up.
#pragma once

#include <Eigen/Core>

#include "engine/lowlevel/low_level_result.h"

namespace fclass {

/// Builds the sensor → object transform (see ObjectFrame): origin = the projection of
/// `object_centroid` (m, sensor frame) onto `ground`, z = ground.normal, x = the
/// sensor's x axis projected onto the plane (its z axis when x is within ~8° of the
/// normal), y = z × x.
ObjectFrame makeObjectFrame(const SupportPlane& ground, const Eigen::Vector3d& object_centroid);

}  // namespace fclass
