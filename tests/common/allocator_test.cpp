#include "common/allocator.h"

#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace codelevel {
namespace {

constexpr std::size_t kControl = std::size_t{1} << 20;  // bytes (1 MiB)
constexpr std::size_t kBlock = std::size_t{4} << 20;    // bytes (4 MiB)

// Written through, so the compiler cannot elide the malloc/free pairs.
void* volatile g_sink = nullptr;

void* touched_block(std::size_t bytes) {
  void* p = std::malloc(bytes);
  if (p != nullptr) std::memset(p, 1, bytes);
  g_sink = p;
  return p;
}

// glibc's default mmaps a 1 MiB block (its threshold starts at 128 KiB; this test binary runs
// nothing before). Freeing it raises glibc's adaptive threshold to ~1 MiB, so 4 MiB blocks would
// still be mmapped; after keep_large_allocations_on_heap() they come from the heap, also when
// freed and requested again.
TEST(Allocator, LargeBlocksComeFromTheHeap) {
  const std::size_t mapped_default = mallinfo2().hblks;
  void* control = touched_block(kControl);
  ASSERT_NE(control, nullptr);
  EXPECT_EQ(mallinfo2().hblks, mapped_default + 1) << "glibc no longer mmaps 1 MiB by default";
  std::free(control);

  keep_large_allocations_on_heap();
  const std::size_t mapped_before = mallinfo2().hblks;
  for (int round = 0; round < 2; ++round) {
    std::vector<void*> blocks;
    for (int i = 0; i < 4; ++i) {
      blocks.push_back(touched_block(kBlock));
      ASSERT_NE(blocks.back(), nullptr);
    }
    EXPECT_EQ(mallinfo2().hblks, mapped_before) << "round " << round;
    for (void* p : blocks) std::free(p);
  }
}

}  // namespace
}  // namespace codelevel
