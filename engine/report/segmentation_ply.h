// Writing a segmented scan as a coloured point cloud (PLY), readable by MeshLab and
// CloudCompare.
#pragma once

#include <string>

#include "engine/io/scan.h"
#include "engine/parts/segmented_scan.h"

namespace fclass {

/// Writes binary PLY (host byte order, little-endian on x86-64) with per vertex `float x, y, z`
/// (object frame, m), `uchar red, green, blue` (engine/report/part_colors.h) and `int part` (part
/// id, -1 none, -2 support plane) — CloudCompare shows `part` as a scalar field. The vertices are
/// the support plane's inliers (when `with_ground`) followed by the segmented points in their
/// order. Throws InputError when the file cannot be written.
void writeSegmentationPly(const SegmentedScan& seg, const Scan& scan, const std::string& path,
                          bool with_ground = true);

}  // namespace fclass
