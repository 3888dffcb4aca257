// The JSON form of a classification (`fclass classify --json`, DESIGN.md contract) and
// of a verification trace (`--trace FILE.json`).
#pragma once

#include <nlohmann/json.hpp>

#include "engine/parts/segmented_scan.h"
#include "engine/search/classifier.h"

namespace fclass {

/// `v` rounded to 1e-6: how every JSON output of fclass writes grades and ratios, so that
/// the same run gives the same bytes.
double roundForJson(double v);

/// A class's functional parts: {name: {"primitives", "pattern", "grade"} | null for an
/// optional part left out}; with `labels_from`, each found part also has "labels", its
/// primitives' labels as the segmentation picture of that scan draws them.
nlohmann::json assignedPartsToJson(const ClassResult& r,
                                   const SegmentedScan* labels_from = nullptr);

/// One class's result: {"class", "variant" (only for a class's variant description),
/// "verdict", "grade", "posterior", "threshold",
/// "parts": {name: {"primitives", "pattern", "grade"} | null for an optional part left
/// out}, "explored_order", "reason" (when not accepted), "search": {counts}}.
nlohmann::json classResultToJson(const ClassResult& r);

/// {"scan", "classification" (null when none), "variant" (when the accepted description
/// is a variant), "grade", "classes" (one entry per description: a class with a variant
/// has two entries of the same "class"), "primitives", "search"}; the caller adds
/// "timing_ms". Deterministic: grades rounded to 1e-6.
nlohmann::json classificationToJson(const Classification& c, const SegmentedScan& seg);

/// {"id": {"steps": [{depth, part, pattern, primitives, grade, posterior, utility,
/// outcome}], "truncated"}} for every class description, keyed by its id ("name" or
/// "name/variant").
nlohmann::json traceToJson(const Classification& c);

/// The verification trees as Graphviz DOT, one cluster per class.
std::string traceToDot(const Classification& c);

}  // namespace fclass
