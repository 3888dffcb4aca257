#include "engine/core/heap_setup.h"

#include <malloc.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace {

/// The kernel's transparent-huge-page mode, the bracketed word of
/// /sys/kernel/mm/transparent_hugepage/enabled ("always", "madvise", "never"), or "".
std::string hugePageMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const size_t a = line.find('['), b = line.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : line.substr(a + 1, b - a - 1);
}

/// The VmFlags line of the mapping in /proc/self/smaps that contains `address`, or "".
std::string vmFlagsAt(uintptr_t address) {
  std::ifstream in("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= address && address < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

}  // namespace

TEST_CASE("setUpHeapForFrames reserves frame room and serves frame-sized blocks from it") {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer brings its own allocator: glibc's heap settings do not apply.
  WARN("AddressSanitizer build: glibc's heap is not in use, nothing to check");
  return;
#endif
  const uintptr_t brk_before = reinterpret_cast<uintptr_t>(sbrk(0));
  fclass::setUpHeapForFrames();
  const uintptr_t brk_after = reinterpret_cast<uintptr_t>(sbrk(0));
  CHECK(brk_after - brk_before >= static_cast<uintptr_t>(fclass::kFrameHeapReserve));
  const size_t mapped_before = mallinfo2().hblks;
  // 4 MB: above glibc's default mmap threshold (128 KiB, at most 32 MiB when adapted).
  const size_t bytes = size_t{4} << 20;
  char* block = static_cast<char*>(std::malloc(bytes));
  REQUIRE(block != nullptr);
  std::memset(block, 1, bytes);
  CHECK(mallinfo2().hblks == mapped_before);  // no mapping of its own...
  // ... but the heap, reaching into the reserved room and no further.
  const uintptr_t end = reinterpret_cast<uintptr_t>(block) + bytes;
  CHECK(end > brk_before);
  CHECK(end <= brk_after);
  CHECK(reinterpret_cast<uintptr_t>(sbrk(0)) == brk_after);
  std::free(block);
  // Where the kernel offers huge pages on request, the reserved room is marked for them.
  const std::string mode = hugePageMode();
  if (mode == "madvise" || mode == "always") {
    INFO("transparent huge pages: " << mode);
    CHECK(vmFlagsAt(brk_after - (size_t{8} << 20)).find(" hg") != std::string::npos);
  } else {
    WARN("transparent huge pages unavailable here (" << mode << "): advice not checked");
  }
}
