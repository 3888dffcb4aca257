// Writing scans as PCD files.
#pragma once

#include <string>

#include "engine/io/scan.h"

namespace fclass {

/// Writes `scan` to `path` as a binary_compressed PCD v0.7 file with fields x y z (F4,
/// metres, sensor frame; holes stay NaN) and, when `with_labels` and the scan has
/// labels, `label` (I4, signed: -1 = no part). WIDTH × HEIGHT is the scan's grid, so
/// organized scans stay organized; VIEWPOINT is the sensor origin with the identity
/// orientation. The same scan always gives the same bytes. Throws fclass::InputError
/// when the file cannot be written, std::invalid_argument for an inconsistent scan
/// (points ≠ width × height, or labels of the wrong length).
void writePcd(const Scan& scan, const std::string& path, bool with_labels);

}  // namespace fclass
