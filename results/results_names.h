// The names a results directory gives that become file names or identities in a store: config
// hashes (DIR/configs/<hash>.toml), study names (DIR/studies/<name>.toml, and the name an export
// writes), numerics versions and run ids. A name outside these forms is refused before it reaches
// a path, so no name can leave its directory.
#pragma once

#include <string>

namespace codelevel::results {

// Whether `text` is one of our config hashes: exactly 16 lowercase hex digits (config_hash).
bool is_config_hash(const std::string& text);

// Whether `text` is a study name: letters, digits, '-', '_' and '.', not starting with '.'.
bool is_study_name(const std::string& text);

// Whether `text` can be the numerics version of one of our runs: letters, digits, '+', '-', '_'
// and '.', e.g. "0b9d92bb6e86+float32" (foreign versions start with "foreign" and are free text).
bool is_numerics_version_name(const std::string& text);

// Whether `run_id` has the shape of one of our run ids, "<16 hex digits>-<decimal seed>-<rest>"
// (make_run_id); a foreign run must never have such an id, or it would stand for one of ours.
bool has_our_run_id_shape(const std::string& run_id);

}  // namespace codelevel::results
