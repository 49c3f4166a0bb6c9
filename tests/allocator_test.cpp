// keep_freed_memory_for_reuse and release_freed_memory, read off glibc's own accounting.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "core/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// A sanitizer brings an allocator of its own, which glibc's figures do not see.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define FA_GLIBC_ALLOCATOR_REPLACED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FA_GLIBC_ALLOCATOR_REPLACED 1
#endif

namespace fa {
namespace {

TEST(Allocator, AFreedLargeBlockStaysForReuseUntilReleased) {
#if !defined(__GLIBC__) || defined(FA_GLIBC_ALLOCATOR_REPLACED)
  GTEST_SKIP() << "the allocator policy is glibc's malloc's";
#else
  keep_freed_memory_for_reuse();
  constexpr size_t kBytes = size_t{256} << 20;  // far above glibc's default mmap threshold
  const struct mallinfo2 before = mallinfo2();
  {
    std::vector<char> block(kBytes, 1);
    const struct mallinfo2 holding = mallinfo2();
    EXPECT_EQ(holding.hblkhd, before.hblkhd);  // from the heap, not a mapping of its own
    EXPECT_GE(holding.arena, before.arena + kBytes);
  }
  const struct mallinfo2 freed = mallinfo2();
  EXPECT_GE(freed.arena, before.arena + kBytes);  // kept: the next stage's arrays reuse it
  EXPECT_GE(freed.fordblks, kBytes);
  release_freed_memory();
  EXPECT_LT(mallinfo2().arena, freed.arena - kBytes / 2);  // given back to the system
#endif
}

}  // namespace
}  // namespace fa
