#include "tools/fclass/batch_shard.h"

#include <cstdio>

#include "engine/core/error.h"

namespace fclass::cli {

BatchShard parseBatchShard(const std::string& text) {
  BatchShard s;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.index, &s.count, &rest) != 2)
    throw InputError("--shard is '" + text + "'; it must be I/N, e.g. 2/8");
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw InputError("--shard is '" + text + "'; I must be in 1.." +
                     std::to_string(s.count < 1 ? 1 : s.count) + " and N >= 1");
  return s;
}

}  // namespace fclass::cli
