// The human-readable form of a classification (`fclass classify` without --json).
#pragma once

#include <string>

#include "engine/parts/segmented_scan.h"
#include "engine/search/classifier.h"

namespace fclass {

/// A verdict line, then one row per class (verdict, grade, P+, the parts with their
/// primitives and patterns, or the reason it was rejected), then the search counts.
std::string classificationTable(const Classification& c, const SegmentedScan& seg);

}  // namespace fclass
