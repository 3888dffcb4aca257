#include "engine/core/heap_setup.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace fclass {

void setUpHeapForFrames() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, static_cast<int>(kFrameHeapReserve));
  // A block larger than all the heap's free space (fordblks) fits no free chunk, so
  // glibc extends the heap by the block plus the pad; the extension is [before, after).
  // Nothing is marked when the heap did not grow (it is not brk-based here, the block
  // went to a mapping of its own, or the kernel refused more).
  const uintptr_t before = reinterpret_cast<uintptr_t>(sbrk(0));
  // volatile: an unused malloc/free pair may otherwise be optimized away.
  void* volatile probe = std::malloc(mallinfo2().fordblks + (size_t{1} << 20));
  const uintptr_t after = reinterpret_cast<uintptr_t>(sbrk(0));
  const uintptr_t huge_page = uintptr_t{2} << 20;
  const uintptr_t lo = (before + huge_page - 1) & ~(huge_page - 1);
  const uintptr_t hi = after & ~(huge_page - 1);
  // A kernel without transparent huge pages refuses the advice; the heap works as before.
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  std::free(probe);
}

}  // namespace fclass
