#include "apps/cli_options.h"

#include <algorithm>
#include <charconv>
#include <iostream>

#include "common/error.h"
#include "harness/run_plan.h"
#include "report/report_declaration.h"

namespace po = boost::program_options;

namespace codelevel::cli {

bool parse_or_help(const po::options_description& desc, const Args& args, po::variables_map& vm) {
  return parse_or_help(desc, po::positional_options_description(), args, vm);
}

namespace {

// An option given an empty value ('--out ""') is an InputError naming it: left as it is, the empty
// value read as the option's absence (a default output directory, every study, no time limit).
void refuse_empty_values(const po::parsed_options& parsed) {
  for (const po::option& o : parsed.options) {
    if (o.position_key != -1 || o.unregistered) continue;
    for (const std::string& v : o.value) {
      if (v.empty()) {
        throw InputError("--" + o.string_key +
                         " is empty (give it a value, or leave the option out)");
      }
    }
  }
}

// A comma-separated override list (--envs, --algos) with no item twice: an InputError naming the
// flag, rather than the study file the list replaces.
std::vector<std::string> split_distinct(const std::string& text, const std::string& option) {
  std::vector<std::string> items = results::split_list(text, option);
  for (auto it = items.begin(); it != items.end(); ++it) {
    if (std::find(items.begin(), it, *it) != it) {
      throw InputError(option + ": '" + *it + "' listed twice in '" + text + "'");
    }
  }
  return items;
}

}  // namespace

po::parsed_options parse_command_line(const po::options_description& desc,
                                      const po::positional_options_description& pos,
                                      const Args& args) {
  try {
    po::parsed_options parsed = po::command_line_parser(args).options(desc).positional(pos).run();
    refuse_empty_values(parsed);
    return parsed;
  } catch (const po::too_many_positional_options_error&) {
    // Without pos every positional argument is collected as unrecognized, in order; the first one
    // beyond the pos.max_total_count() that pos takes is the stray one.
    const po::parsed_options bare = po::command_line_parser(args).options(desc).run();
    const std::vector<std::string> positional =
        po::collect_unrecognized(bare.options, po::include_positional);
    const std::size_t allowed = pos.max_total_count();
    if (positional.size() <= allowed) throw;
    throw InputError(allowed == 0
                         ? "unexpected argument '" + positional[allowed] +
                               "' (this command takes options only; see --help)"
                         : "unexpected argument '" + positional[allowed] +
                               "' (this command takes " + std::to_string(allowed) +
                               (allowed == 1 ? " positional argument" : " positional arguments") +
                               "; see --help)");
  }
}

bool parse_or_help(const po::options_description& desc,
                   const po::positional_options_description& pos, const Args& args,
                   po::variables_map& vm) {
  po::store(parse_command_line(desc, pos, args), vm);
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return false;
  }
  po::notify(vm);
  return true;
}

void validate(boost::any& out, const std::vector<std::string>& values, Seed*, int) {
  const std::string& text = po::validators::get_single_string(values);
  Seed seed;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, seed.value);
  // from_chars takes no '+' sign; it does take a '-' sign for an unsigned type only to fail.
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw po::invalid_option_value(text);
  }
  out = seed;
}

results::Study load_study_to_train(const std::string& study_arg) {
  results::Study study = results::load_study(study_arg, harness::check_config_value);
  report::report_declaration(study);
  return study;
}

void StudyOverrideFlags::add_to(po::options_description& desc) {
  desc.add_options()("agents", po::value(&agents), "override agents per cell")(
      "steps", po::value(&steps), "override the env-step budget per agent")(
      "envs", po::value(&envs), "override the tasks (comma-separated env ids)")(
      "algos", po::value(&algos), "override the algorithms (comma-separated preset names)")(
      "set", po::value(&sets)->composing(), "config override for every cell: --set key=value");
}

results::StudyOverrides StudyOverrideFlags::overrides(const po::variables_map& vm) const {
  results::StudyOverrides o;
  if (vm.count("agents")) o.agents = agents;
  if (vm.count("steps")) o.steps = steps;
  if (vm.count("envs")) o.envs = split_distinct(envs, "--envs");
  if (vm.count("algos")) o.algos = split_distinct(algos, "--algos");
  o.sets = sets;
  return o;
}

std::vector<std::string> StudyOverrideFlags::sweep_args(const po::variables_map& vm) const {
  std::vector<std::string> a;
  if (vm.count("agents")) a.insert(a.end(), {"--agents", std::to_string(agents)});
  if (vm.count("steps")) a.insert(a.end(), {"--steps", std::to_string(steps)});
  if (vm.count("envs")) a.insert(a.end(), {"--envs", envs});
  if (vm.count("algos")) a.insert(a.end(), {"--algos", algos});
  for (const auto& s : sets) a.insert(a.end(), {"--set", s});
  return a;
}

}  // namespace codelevel::cli
