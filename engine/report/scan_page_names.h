// File names for the per-scan pages of a batch report, one per manifest row.
#pragma once

#include <string>
#include <vector>

namespace fclass {

/// One base name per entry of `manifest_files` (the manifest's `file` column as
/// written, in row order): the path without leading "./" and "../" components, '/'
/// and every character but letters, digits, '.', '_' and '-' as '_'; a name already
/// taken by an earlier row gets "-2", "-3", … Depends only on the column's text, never
/// on where the manifest or the data are, so the names are the same on every machine
/// and for every shard of the same manifest.
std::vector<std::string> scanPageNames(const std::vector<std::string>& manifest_files);

}  // namespace fclass
