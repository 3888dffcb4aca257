// PLY point files (our own parser).
#pragma once

#include <string>

#include "engine/io/read_options.h"
#include "engine/io/scan.h"

namespace fclass {

/// Reads the `vertex` element of a PLY file (format ascii, binary_little_endian or
/// binary_big_endian 1.0): properties x, y, z of any scalar type, optional integer
/// `label`; other properties and elements (faces, ...) are skipped.
///
/// Grid: when the header has `obj_info num_cols W` and `obj_info num_rows H` (the
/// Stanford range-scan convention) and the vertex count is W·H, the scan is organized
/// row-major (vertex v·W + u is pixel (u, v)) and NaN / zero-depth vertices are holes.
/// Coordinates in file units.
Scan readPly(const std::string& path, const ReadOptions& options);

}  // namespace fclass
