// JSON Schemas (draft-07) for class and design-pattern files, generated from the
// catalog of components so that editors complete and check what people type.
// schemas/*.schema.json are this generator's output, checked in; a test compares them.
#pragma once

#include <string>

#include "engine/model/component_spec.h"

namespace fclass {

/// Schema of classes.d/<class>.yaml, pretty-printed with a trailing newline.
std::string classFileSchema(const Catalog& catalog);

/// Schema of design_patterns/<generic_part>.yaml, pretty-printed with a trailing newline.
std::string designPatternFileSchema(const Catalog& catalog);

/// The schema file names the generator writes, in order: "class.schema.json",
/// "design_pattern.schema.json".
std::vector<std::string> schemaFileNames();

/// The schema text for one of schemaFileNames().
std::string schemaText(const std::string& file_name, const Catalog& catalog);

}  // namespace fclass
