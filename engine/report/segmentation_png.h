// A picture of a segmented scan: parts in colour (engine/report/part_colors.h), each
// labelled at its centroid with its kind and id — "S3" stick, "B4" bent (deformed)
// stick, "P2" plate, "D5" deformed plate — the support plane grey, container apertures
// drawn as white circles, and a title line.
#pragma once

#include <string>

#include "engine/io/scan.h"
#include "engine/parts/segmented_scan.h"
#include "engine/report/image.h"

namespace fclass {

struct SegmentationImageOptions {
  /// Organized scans are drawn on their own grid, cropped to the segmented points plus
  /// `margin` pixels and enlarged by an integer factor up to `target_width`. Unorganized
  /// scans are splatted into a `target_width` × 3/4 view from the sensor position.
  int target_width = 640;
  int margin = 24;
  std::string title;  ///< first line of the title bar (e.g. the file name)
};

/// The label of a part: kind letter (S, B, P, D) followed by the id.
std::string partLabel(const PrimitivePart& p);

RgbImage renderSegmentation(const SegmentedScan& seg, const Scan& scan,
                            const SegmentationImageOptions& options = {});

/// renderSegmentation + writePng (InputError when the file cannot be written).
void writeSegmentationPng(const SegmentedScan& seg, const Scan& scan, const std::string& path,
                          const SegmentationImageOptions& options = {});

}  // namespace fclass
