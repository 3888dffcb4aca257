// PCD files: our own header validation, then PCL's reader for ascii bodies and our own
// decoding (with PCL's LZF) for binary and binary_compressed ones.
#pragma once

#include <string>

#include "engine/io/read_options.h"
#include "engine/io/scan.h"

namespace fclass {

/// Reads a PCD file (ascii, binary or binary_compressed; v0.6/v0.7) with fields x, y, z
/// (F4 or F8) and optionally `label` (integer). HEIGHT > 1 makes an organized scan.
/// The header is validated against the file before the body is read: field lists of equal
/// length, sizes that fit the types, WIDTH·HEIGHT = POINTS, POINTS ≤ max_points, and
/// enough data bytes (binary), data lines (ascii) or a consistent compressed block.
/// VIEWPOINT's translation becomes Scan::sensor_origin. Coordinates in file units.
Scan readPcd(const std::string& path, const ReadOptions& options);

}  // namespace fclass
