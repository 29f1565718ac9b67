// Recording a proven equivalence of numerics versions: appends an [[equivalent]] entry to an
// equivalence file (reference/numerics-equivalences.toml, common/numerics_version.h), after which
// builds of `version` store their runs under the older version.
#pragma once

#include <string>

#include "common/numerics_version.h"

namespace codelevel::harness {

// Why `version` cannot be recorded as equivalent to `same_as` in the equivalence file `path`
// ("" if it can): it is already listed there, or `same_as` resolves to `version` itself. Throws
// InputError naming the file if it is malformed.
std::string equivalence_refusal(const std::string& path, const std::string& version,
                                const std::string& same_as);

// Appends `entry` (its same_as replaced by its canonical form) to `path`, creating the file with
// a header comment if it is missing; the file is replaced whole (temp file + rename) and read back.
// Returns the entry as written. Throws InputError naming the file if equivalence_refusal() refuses
// or the file cannot be written.
NumericsEquivalence record_numerics_equivalence(const std::string& path, NumericsEquivalence entry);

}  // namespace codelevel::harness
