// Turning a YAML parser error into a Diagnostic a model author can act on: yaml-cpp's
// terse messages ("end of map flow not found") are said plainly, and an unclosed '[' or
// '{' is reported where it was opened rather than where the parser gave up.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "engine/core/error.h"

namespace fclass {

/// The Diagnostic for `error`, raised while parsing `text` (the whole file `file`).
Diagnostic yamlSyntaxError(const std::string& file, const std::string& text,
                           const YAML::Exception& error);

}  // namespace fclass
