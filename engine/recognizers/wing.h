// wing: a plate attached to a central part (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment; writes nothing.
ComponentSpec wingSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl wingImpl();

/// True when `p` can be a wing's surface: a plate, or a flat strip the segmentation calls
/// a stick (a wing is long for its chord: its span is 2-5 times the chord on aircraft and
/// their models). A strip, straight or bent (a nacelle under it, a dihedral: its bending
/// is wingObstacle's to bound), is at least twice as wide as thick (a wing's section is
/// 8-15 % of its chord, the noise adds a few mm) and fills at least 30 % of its
/// rectangle (a tapered, swept or delta planform fills 40-70 %, less where the fuselage
/// hides its root).
bool isWingSurface(const PrimitivePart& p);

/// The surface normal of a wing surface (isWingSurface): a plate's `direction`, a strip's
/// thinnest principal axis (axes column 2). Unit, object frame.
Eigen::Vector3d wingNormal(const PrimitivePart& p);

/// True when part `p` and the parts `attachment` may join out of the scan's sight, in
/// the band removed with the support plane: each has points lying low (at most `max_gap`
/// above the removed band at their range), and the closest two such points are at most
/// p's length apart. A model's low wing runs to the fuselage a centimetre or two above
/// the floor, where the band takes its root; the scan can show no gap there.
bool joinedUnderBand(const SegmentedScan& scan, const PrimitivePart& p,
                     const std::vector<int>& attachment, double max_gap);

/// Why part `p` cannot be a wing attached to `attachment` (empty: it can): it must be a
/// wing surface (isWingSurface), deformed at most `max_deformation`, not one of the
/// attachment's parts, and (when `attachment` is not empty) connected to it within
/// `max_gap`, by occlusion or under the removed band (joinedUnderBand). With
/// `any_stick`, every stick counts as a surface too (a small fin seen edge-on, whose
/// thickness and height the sensor does not tell apart).
std::string wingObstacle(const SegmentedScan& scan, const PrimitivePart& p,
                         const std::vector<int>& attachment, double max_deformation, double max_gap,
                         bool any_stick = false);

}  // namespace fclass
