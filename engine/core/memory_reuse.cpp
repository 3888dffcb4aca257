#include "engine/core/memory_reuse.h"

#include <malloc.h>

namespace fclass {

void keepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace fclass
