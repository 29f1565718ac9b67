// Process-wide heap settings for the numeric hot paths.
#pragma once

namespace codelevel {

// Makes glibc's malloc serve large blocks (batch matrices, TRPO temporaries) from the heap and
// keep freed memory, instead of mmap/munmap per call: with glibc's adaptive threshold a block of
// >= 128 KiB was sometimes mapped fresh on every call, so each call page-faulted and zeroed its
// pages (measured: one TRPO step 1.9 ms or 9 ms depending on what ran before it). Call once at
// the start of main().
void keep_large_allocations_on_heap();

}  // namespace codelevel
