#include "engine/core/memory_reuse.h"

#include <malloc.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>

TEST_CASE("after keepFreedMemoryForReuse a frame-sized block comes from the heap") {
  fclass::keepFreedMemoryForReuse();
  const size_t mapped_before = mallinfo2().hblks;
  // 4 MB: above glibc's default mmap threshold (128 KiB, at most 32 MiB when adapted).
  const size_t bytes = size_t{4} << 20;
  char* block = static_cast<char*>(std::malloc(bytes));
  REQUIRE(block != nullptr);
  std::memset(block, 1, bytes);
  CHECK(mallinfo2().hblks == mapped_before);  // no new mapping for it
  std::free(block);
}
