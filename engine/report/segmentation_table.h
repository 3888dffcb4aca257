// The human-readable listing of a segmented scan (`fclass segment` without --json).
#pragma once

#include <string>

#include "engine/parts/segmented_scan.h"

namespace fclass {

/// One line per part (id, label, points, dimensions in cm, area in cm², deformation,
/// convexity, quadric, height range), then relations, containers and blobs.
std::string segmentationTable(const SegmentedScan& seg);

}  // namespace fclass
