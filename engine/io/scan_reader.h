// Reading range scans from files, dispatched by file extension through a registry.
//
// Formats (see each reader's header for details): .pcd (PCL; ascii, binary,
// binary_compressed; organized or not), .ply (ascii, binary little/big endian; a grid
// from `obj_info num_cols/num_rows`), .xyz (whitespace-separated text, unorganized).
#pragma once

#include <string>

#include "engine/core/registry.h"
#include "engine/io/read_options.h"
#include "engine/io/scan.h"

namespace fclass {

/// Reads one file into a Scan in metres. `ReadOptions::units` tells the unit of the
/// coordinates in the file. NaN and zero-depth points are holes; unorganized scans
/// have their holes removed. Throws InputError ("<file>: <what is wrong>") for a
/// missing or unreadable file, an unknown extension, a malformed or lying header, a
/// truncated file, more than `max_points` points, zero points or no valid point.
Scan readScan(const std::string& path, const ReadOptions& options = {});

/// A format reader: parses `path` into a Scan in file units (scaling, hole marking and
/// the common checks are readScan's job). Throws InputError.
using ScanReaderFn = Scan (*)(const std::string& path, const ReadOptions& options);

/// The readers by lower-case extension without the dot ("pcd", "ply", "xyz").
const Registry<ScanReaderFn>& scanReaders();

}  // namespace fclass
