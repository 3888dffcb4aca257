// Parsing the text of a model file into its one YAML document, with every parser
// failure as a Diagnostic: syntax errors, a second document, and input on which
// yaml-cpp's own multi-document loop would not terminate (YAML::LoadAll spins forever
// on a stray top-level ',' — found by the model-loader fuzzer).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fclass {

/// The document of `text` (a null node for an empty document), or nullopt after adding
/// the reason to `diagnostics`.
std::optional<YAML::Node> parseYamlDocument(const std::string& file, const std::string& text,
                                            std::vector<Diagnostic>& diagnostics);

}  // namespace fclass
