#include "tools/fclass/commands.h"

namespace fclass::cli {

const std::vector<AddCommand>& commandManifest() {
  static const std::vector<AddCommand> manifest = {
      addCheckCommand,
      addScanCommand,
      addSynthCommand,
      addSegmentCommand,
      addHypothesesCommand,
      addClassifyCommand,
      addBatchCommand,
  };
  return manifest;
}

}  // namespace fclass::cli
