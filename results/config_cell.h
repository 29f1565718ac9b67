// The configuration of one of our imported runs (DIR/configs/<hash>.toml) and the cell it stands
// for. A configuration must hash to its name (the FNV-1a digest of its canonical TOML text, as
// config_hash computes it) and parse as TOML with its algo and env; the cell a run is listed in
// must be the cell of its study that its configuration is: the cell's algorithm and task, each of
// its grid (or design) values, the study's `set` values and its budget. The results layer cannot
// resolve configurations (algos/): without a ConfigReader from the caller, a late key that a
// configuration omits (it holds its default, algos/train_config.h) fits any value that no
// configuration of the same study sets explicitly.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "results/cell.h"
#include "results/study.h"

namespace codelevel::results {

// One parsed configuration.
struct RunConfig {
  std::string text;   // as in the file (runs.config_toml)
  toml::table table;  // parsed (with a ConfigReader: every key)
  std::string algo;   // its algo
  std::string env;    // its env
};

// The configuration layer's reading of a configuration text (for the caller that can resolve one,
// algos/train_config.h): the hash of the configuration it sets (config_hash(parse_config_toml))
// and every key's value as TOML, the late keys that the canonical text omits at their defaults
// included (to_toml + late_keys_at_default).
struct ConfigReading {
  std::string hash;
  std::string values;
};

// Reads `text`; throws InputError naming `source` if it is no valid configuration.
using ConfigReader =
    std::function<ConfigReading(const std::string& text, const std::string& source)>;

// Checks the text of DIR/configs/<hash>.toml; throws InputError naming `source` (and the line)
// unless it hashes to `hash`, is TOML and sets algo and env as strings, and, given `reader`,
// unless the configuration it sets hashes to `hash` too (the text is valid and canonical). With a
// reader, the configuration's table holds every key (cells are then matched exactly).
RunConfig check_run_config(const std::string& text, const std::string& hash,
                           const std::string& source, const ConfigReader& reader = {});

// Whether the configuration value `node` is what the --set text `text` sets (a grid value or
// study `set` value): booleans true/1 and false/0, numbers by value, strings as text, integer
// lists as "[a, b]" or "a,b".
bool config_value_is(const toml::node& node, const std::string& text);

// Which configurations fit which cells of one study.
class StudyCellFit {
 public:
  // `configs`: the configurations of every run the study lists (they decide which values are set
  // explicitly somewhere, see above).
  StudyCellFit(const Study& study, const std::vector<const RunConfig*>& configs);

  // "" if a run of configuration `config` can be cell `cell` of the study, else why not.
  std::string mismatch(const RunConfig& config, const Cell& cell) const;

 private:
  // "" if `config` holds `key` = `value` (or omits `key` and no configuration of the study sets
  // it to `value`), else why not.
  std::string value_mismatch(const RunConfig& config, const std::string& key,
                             const std::string& value) const;

  const Study& study_;
  std::vector<const RunConfig*> configs_;
};

}  // namespace codelevel::results
