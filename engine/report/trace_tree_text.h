// The verification trees of a classification as indented text, one tree per class:
// what `--trace` records, readable without Graphviz.
#pragma once

#include <string>

#include "engine/search/classifier.h"

namespace fclass {

/// For each class "CLASS: VERDICT (grade G)", then one line per search step, indented
/// two spaces per depth below it: "part: pattern [primitive ids] grade G  P+ P  outcome", or "part:
/// outcome" for a step without a hypothesis.
std::string traceToTree(const Classification& c);

}  // namespace fclass
