#pragma once
// How the C library's allocator hands a large mesh's arrays back and forth. glibc's malloc serves
// blocks above its mmap threshold (128 kB, adapting up to 32 MB) by mmap and returns the heap's free
// top to the system beyond its trim threshold, so at 1.7M faces most of every stage's arrays (a
// distance field, a topology, a Newton system's factor) arrive as fresh pages that the kernel
// zeroes on first touch: kitten x16's segment stage spent 6-8 of its 31-35 s in the kernel, and
// took 24-27 s with the blocks kept (the whole unwrap 0.88 times the wall time; bench/RESULTS.md,
// "Freed memory kept for reuse"). Other C libraries: no effect.

namespace fa {

//! Keeps freed memory with the process for the next allocation instead of returning it to the
//! system at once: no block is served by mmap below 1 GiB and the heap is not trimmed below 1 GiB
//! of free top. Process-wide, so it is for programs to call (the featureatlas command does), not
//! for the library: a host application keeps its own allocator policy. The memory a stage freed
//! stays resident until release_freed_memory() or the next stage reuses it.
void keep_freed_memory_for_reuse();

//! Returns the memory freed so far, in every arena, to the system (glibc's malloc_trim): between
//! stages, so that what one stage freed and the next does not reuse is not counted in the peak.
void release_freed_memory();

}  // namespace fa
