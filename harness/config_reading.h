// The configuration layer's reading of a stored configuration text, for `import`
// (results/config_cell.h's ConfigReader): the hash of the configuration the text sets and its
// every value, late keys at their defaults included, so that an imported run's hash and cell are
// checked exactly.
#pragma once

#include <string>

#include "results/config_cell.h"

namespace codelevel::harness {

// Parses `text` as a training configuration (algos/train_config.h) and returns its hash and
// values; throws InputError naming `source` if it is no valid configuration.
results::ConfigReading read_config_for_import(const std::string& text, const std::string& source);

}  // namespace codelevel::harness
