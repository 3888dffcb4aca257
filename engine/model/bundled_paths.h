// Where the bundled classes.d/, design_patterns/ and schemas/ are found at run time.
#pragma once

#include <string>

namespace fclass {

/// The folder holding the bundled classes.d/, design_patterns/ and schemas/: the
/// environment variable FCLASS_DATA_DIR if set, else the source tree this build came
/// from if it still exists, else the installed share/fclass.
std::string bundledDataDir();

std::string bundledClassesDir();   ///< bundledDataDir() + "/classes.d"
std::string bundledPatternsDir();  ///< bundledDataDir() + "/design_patterns"
std::string bundledSchemasDir();   ///< bundledDataDir() + "/schemas"

}  // namespace fclass
