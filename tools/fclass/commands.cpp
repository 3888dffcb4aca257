#include "tools/fclass/commands.h"

namespace fclass::cli {

const std::vector<AddCommand>& commandManifest() {
  static const std::vector<AddCommand> manifest = {
      addCheckCommand,
      addSegmentCommand,
  };
  return manifest;
}

}  // namespace fclass::cli
