// The JSON form of a segmented scan (`fclass segment --json`, and the "primitives" of
// `fclass classify --json`). Lengths in metres, areas in m², angles in radians (with a
// `_deg` twin for reading), object frame unless a key says `_sensor`.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/parts/segmented_scan.h"

namespace fclass {

/// One primitive part: id, kind ("stick" | "plate"), deformed, points, cluster, and every
/// property of PrimitivePart (see primitive_part.h), including the quadric and the
/// representative points.
nlohmann::json partToJson(const PrimitivePart& p, int cluster);

/// {"scan", "ground", "frame", "clusters", "primitives", "relations", "blobs",
///  "containers", "timing_ms"}. Everything but "timing_ms" is deterministic; values are
/// rounded to 1e-6 (micrometres / microradians) so that the text is stable.
nlohmann::json segmentationToJson(const SegmentedScan& seg);

}  // namespace fclass
