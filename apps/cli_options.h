// Command-line plumbing shared by the codelevel subcommands.
#pragma once

#include <boost/any.hpp>
#include <boost/program_options.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "results/study.h"

namespace codelevel::cli {

// Parses args against desc into vm (then runs notify, which enforces required options); on
// --help prints desc and returns false, so the command returns 0 without doing anything.
bool parse_or_help(const boost::program_options::options_description& desc, const Args& args,
                   boost::program_options::variables_map& vm);

// Parses args against desc and pos without storing them; an argument beyond what pos takes is an
// InputError naming it (Boost's own error says only "too many positional options"), and so is an
// option given an empty value.
boost::program_options::parsed_options parse_command_line(
    const boost::program_options::options_description& desc,
    const boost::program_options::positional_options_description& pos, const Args& args);

// parse_or_help with positional arguments (`pos`) as well.
bool parse_or_help(const boost::program_options::options_description& desc,
                   const boost::program_options::positional_options_description& pos,
                   const Args& args, boost::program_options::variables_map& vm);

// A --seed value: a decimal integer in [0, 2^64 - 1]. Boost reads "-3" into an unsigned integer
// as 2^64 - 3; a Seed option rejects a sign, or anything but digits, as an invalid argument.
struct Seed {
  std::uint64_t value = 0;  // the seed
};

// Parses a Seed option's text for Boost.Program_options (found by argument-dependent lookup);
// throws invalid_option_value, whose message names the option and the argument.
void validate(boost::any& out, const std::vector<std::string>& values, Seed*, int);

// Loads a study to train (sweep, slurm): its file and every configuration value, and its [report]
// section, so that a bad entry of what its report will read is an InputError before any training
// rather than after it (report/report_declaration.h).
results::Study load_study_to_train(const std::string& study_arg);

// The study-override flags shared by `sweep` and `slurm`: --agents --steps --envs --algos --set.
struct StudyOverrideFlags {
  int agents = 0;                 // agents per cell
  std::int64_t steps = 0;         // env-step budget per agent
  std::string envs;               // comma-separated env ids
  std::string algos;              // comma-separated preset names
  std::vector<std::string> sets;  // config overrides key=value, for every cell

  // Adds the five options to desc.
  void add_to(boost::program_options::options_description& desc);
  // The overrides given on the command line (flags absent from vm are left unset).
  results::StudyOverrides overrides(const boost::program_options::variables_map& vm) const;
  // The given flags again, as arguments of a `codelevel sweep` command line.
  std::vector<std::string> sweep_args(const boost::program_options::variables_map& vm) const;
};

}  // namespace codelevel::cli
