// Reading parameter values from YAML against their declared specs.
#pragma once

#include <string>
#include <vector>

#include "engine/model/parameter.h"
#include "engine/model/yaml_reader.h"

namespace fclass {

/// Reads a distribution such as `{gaussian: {mean: 45, sigma: 7}, units: cm}` into SI
/// units, checking it against `spec` (dimension, quantity-only, kind parameters).
std::optional<Distribution> readDistribution(YamlReader& reader, const YAML::Node& node,
                                             const std::string& path, const ParamSpec& spec);

/// Reads the `params:` mapping of a part, relation, test or pattern (`node` may be
/// null when absent). Every declared parameter ends up in the result: given values
/// validated, defaults filled in; undeclared names and missing required ones are
/// reported. `owner` names the component in messages, e.g. "recognizer 'placeable'".
ParamSet readParams(YamlReader& reader, const YAML::Node* node, const std::string& path,
                    const std::vector<ParamSpec>& specs, const std::string& owner);

}  // namespace fclass
