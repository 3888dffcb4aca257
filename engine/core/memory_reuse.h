// Process-wide allocator setting for programs that run the pipeline on whole frames.
#pragma once

namespace fclass {

/// Makes glibc keep freed memory for reuse: blocks up to 32 MiB come from the heap
/// (not fresh mappings) and the heap is never trimmed back to the kernel. The stages
/// allocate and free frame-sized buffers (a 640×480 frame's normals, labels, flags:
/// 0.3–4 MB each) one after another; with glibc's defaults each is mapped afresh and
/// every stage pays page faults on new zeroed pages (about a fifth of a segment run).
/// Call once, at the start of main, before the first large allocation.
void keepFreedMemoryForReuse();

}  // namespace fclass
