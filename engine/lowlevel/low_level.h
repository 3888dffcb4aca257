// The whole low level on one scan: support plane → object isolation → normals →
// jump/crease edges → region growing → region graph (paper section 4.1).
#pragma once

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/low_level_result.h"

namespace fclass {

/// Runs every low-level stage on `scan` (organized or not). Throws InputError when the
/// options are invalid or the scan has too few valid points to find an object.
/// Deterministic: the same scan and options give the same result.
LowLevelResult runLowLevel(const Scan& scan, const LowLevelOptions& options);

}  // namespace fclass
