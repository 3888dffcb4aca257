// leg: a stick, or several sticks joined, reaching from the ground up to a part it holds
// (paper 4.3.1).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads supported_surface; writes nothing.
ComponentSpec legSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl legImpl();

/// A part seen as a leg: a stick, or a plate fitted by a cylinder or cone (a column seen
/// from one side). Object frame, m / rad.
struct LegShape {
  int part = -1;
  Eigen::Vector3d bottom = Eigen::Vector3d::Zero(), top = Eigen::Vector3d::Zero();
  double length = 0;     ///< m, along the (bent) axis
  double thickness = 0;  ///< m, diameter
  double tilt = 0;       ///< rad, between the axis and up
};

/// The leg shape of `p`, or nullopt when it is neither a stick nor a cylindrical plate.
std::optional<LegShape> legShape(const PrimitivePart& p);

/// The legs part `p` of `scan` holds. A bent stick whose lower half stands on feet
/// (legs joined by a rail or apron into one part, as segmentation at range or a sled
/// frame gives: a U holds two legs, an L one) holds one leg per foot, each from the
/// foot's lowest point straight up to the highest point of the part above it, as thick
/// as the foot; every other part, legShape(p), a straight stick at most as thick as
/// the median width of its slices (a leg flaring into the seat above it is as thick as
/// its shaft).
std::vector<LegShape> legShapes(const SegmentedScan& scan, const PrimitivePart& p);

}  // namespace fclass
