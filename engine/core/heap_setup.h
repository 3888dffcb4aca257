// Process-wide allocator setting for programs that run the pipeline on whole frames.
#pragma once

namespace fclass {

/// Heap growth (bytes of address space reserved at once) that setUpHeapForFrames asks
/// of glibc: room for a 640×480 frame's buffers without growing the heap again.
constexpr long kFrameHeapReserve = 96L << 20;

/// Sets glibc's heap up for frame-sized buffers (a 640×480 frame's normals, labels,
/// flags: 0.3–4 MB each, allocated and freed stage after stage). Call once at the start
/// of main, before the first large allocation.
/// - Freed memory is kept for reuse: blocks up to 32 MiB come from the heap instead of
///   fresh mappings, and the heap is never trimmed back to the kernel.
/// - The heap grows by kFrameHeapReserve at once, and that range is marked for
///   transparent huge pages (where the kernel offers them on request: "madvise" or
///   "always" in /sys/kernel/mm/transparent_hugepage/enabled), so touching a new
///   2 MiB of buffers costs one page fault instead of 512.
/// With glibc's defaults every stage paid page faults on new zeroed 4 KiB pages: on
/// this project's virtual machines about a third of a one-scan `fclass segment` run.
/// Only address space is reserved; memory is committed as it is touched.
void setUpHeapForFrames();

}  // namespace fclass
