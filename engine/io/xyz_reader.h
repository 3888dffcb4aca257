// XYZ text point files.
#pragma once

#include <string>

#include "engine/io/read_options.h"
#include "engine/io/scan.h"

namespace fclass {

/// Reads one point per line, "x y z" separated by spaces, tabs or commas; further
/// columns are ignored; blank lines and lines starting with '#' or '//' are skipped.
/// Always unorganized. A line without three numbers is an error naming its line.
/// Coordinates in file units.
Scan readXyz(const std::string& path, const ReadOptions& options);

}  // namespace fclass
