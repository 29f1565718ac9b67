#include "common/allocator.h"

#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace codelevel {
namespace {

// With glibc's defaults a 1 MiB block is mmapped (the threshold starts at 128 KiB); after
// keep_large_allocations_on_heap() it must come from the heap, also after being freed and
// requested again.
TEST(Allocator, LargeBlocksComeFromTheHeap) {
  keep_large_allocations_on_heap();
  const std::size_t mapped_before = mallinfo2().hblks;
  for (int round = 0; round < 2; ++round) {
    std::vector<void*> blocks;
    for (int i = 0; i < 4; ++i) {
      void* p = std::malloc(std::size_t{1} << 20);
      ASSERT_NE(p, nullptr);
      std::memset(p, i, std::size_t{1} << 20);
      blocks.push_back(p);
    }
    EXPECT_EQ(mallinfo2().hblks, mapped_before) << "round " << round;
    for (void* p : blocks) std::free(p);
  }
}

}  // namespace
}  // namespace codelevel
