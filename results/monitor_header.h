// The first line of a baselines / Stable-Baselines3 monitor.csv: '#' and a JSON object written by
// the Monitor wrapper, e.g. #{"t_start": 1637082108.19, "env_id": "Hopper-v3"}. Only the two keys
// the conversion uses are read: env_id (to check the file against the cell it is converted as) and
// t_start (the wall time its `t` column counts from, to order the episodes of several env files).
#pragma once

#include <optional>
#include <string>

namespace codelevel::results {

// What a monitor file's header says.
struct MonitorHeader {
  std::string env_id;             // the env id it names ("" when absent or null)
  std::optional<double> t_start;  // the wall time `t` counts from (absent: unknown)
};

// Parses the header line (without its leading '#'; a trailing CR is ignored); throws InputError
// naming `source` when it is not a JSON object or env_id / t_start have the wrong type.
MonitorHeader parse_monitor_header(const std::string& json, const std::string& source);

// `text` without a leading UTF-8 byte order mark (written by some Windows tools and editors).
std::string without_utf8_bom(std::string text);

}  // namespace codelevel::results
