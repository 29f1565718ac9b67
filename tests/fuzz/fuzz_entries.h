// Entry functions of the fuzz targets (tests/fuzz/CMakeLists.txt): each feeds one input to one
// parser of outside input the way the command that reads it does. Malformed input must end in a
// codelevel::InputError; any other exception, a crash, a sanitizer report, a hang or unbounded
// memory is a finding. The libFuzzer mains and the corpus replay test call these same functions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace codelevel::fuzz {

// A fuzz entry: parses `size` bytes at `data`; returns 0 or throws InputError on rejected input.
using FuzzEntry = int (*)(const std::uint8_t* data, std::size_t size);

// results CSV (csv_text.h): read_maybe_gzip of the bytes as a file, parse_csv, then every field
// through parse_exact_number / parse_integer; a table and its numbers must survive a write and
// re-read unchanged.
int fuzz_one_csv_text(const std::uint8_t* data, std::size_t size);

// A study TOML (results/study.h) as `codelevel sweep --study FILE` reads it (parse_study with the
// configuration check), its canonical form read back, and its [report] declaration.
int fuzz_one_study(const std::uint8_t* data, std::size_t size);

// `codelevel import DIR`: the input is split into the files of a results directory at lines
// "== <name>" (studies/<x>.toml, configs/<x>.toml, runs.csv, study_runs.csv, iterations.csv,
// episodes.csv, diagnostics.csv, timing.csv, each optionally ".gz"), imported into a fresh store.
int fuzz_one_results_import(const std::uint8_t* data, std::size_t size);

// `codelevel convert`: the first byte picks monitor (even) or CleanRL (odd), the rest is the file
// converted into a results directory (results/foreign_runs.h).
int fuzz_one_foreign_runs(const std::uint8_t* data, std::size_t size);

// `codelevel env replay --actions FILE`: the first byte picks the action width (1 + byte % 17),
// the rest is the actions CSV (envs/action_sequence.h); every row is then read back.
int fuzz_one_actions(const std::uint8_t* data, std::size_t size);

// The reference data TOML files (stats/data_file.h): the first byte picks a paper results table
// (0), the hyperparameter tables (1) or the published numbers of other implementations (2)
// (byte % 3), the rest is the file.
int fuzz_one_data_file(const std::uint8_t* data, std::size_t size);

// A run's configuration TOML (algos/train_config.h, runs.config_toml of an import) read by
// parse_config_toml; the lines after a line "--" are --set key=value overrides applied to the ppo
// preset on Hopper-v2.
int fuzz_one_train_config(const std::uint8_t* data, std::size_t size);

// A named entry.
struct NamedEntry {
  std::string name;  // the target's name without "fuzz_" (its corpus folder)
  FuzzEntry entry;
};

// Every entry above, by name.
const std::vector<NamedEntry>& fuzz_entries();

}  // namespace codelevel::fuzz
