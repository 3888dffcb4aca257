// `--stride N`, shared by every command that reads a scan to segment it (segment,
// classify, hypotheses, batch): ReadOptions::stride.
#pragma once

#include <CLI/CLI.hpp>

#include "engine/io/read_options.h"

namespace fclass::cli {

/// Registers `--stride N` on `cmd`, writing to `stride` (which must outlive the parse).
inline void addStrideOption(CLI::App& cmd, int& stride) {
  cmd.add_option("--stride", stride,
                 "process every N-th row and column of the scan (N^2 times fewer points: "
                 "faster on dense frames; parts a few pixels wide may be lost; default 1)")
      ->check(CLI::Range(1, ReadOptions::kMaxStride));
}

}  // namespace fclass::cli
