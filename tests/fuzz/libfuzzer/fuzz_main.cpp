// The libFuzzer entry of one fuzz target: CODELEVEL_FUZZ_ENTRY names its function
// (tests/fuzz/fuzz_entries.h); a rejected input (InputError) is not a finding.
#include <cstddef>
#include <cstdint>

#include "common/error.h"
#include "tests/fuzz/fuzz_entries.h"

// Called by libFuzzer with each input.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    return codelevel::fuzz::CODELEVEL_FUZZ_ENTRY(data, size);
  } catch (const codelevel::InputError&) {
    return 0;
  }
}
