#include "harness/config_reading.h"

#include "algos/train_config.h"

namespace codelevel::harness {

results::ConfigReading read_config_for_import(const std::string& text, const std::string& source) {
  const TrainConfig c = parse_config_toml(text, source);
  return {config_hash(c), to_toml(c) + late_keys_at_default(c)};
}

}  // namespace codelevel::harness
