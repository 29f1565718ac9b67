#include "common/allocator.h"

#include <malloc.h>

namespace codelevel {

void keep_large_allocations_on_heap() {
  // Fixed thresholds also switch off glibc's dynamic threshold adjustment.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // bytes: blocks below 32 MiB (glibc's maximum) use the heap
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // bytes of free heap top kept before returning to the OS
}

}  // namespace codelevel
