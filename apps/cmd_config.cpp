// `codelevel config show --algo A --env E [--set k=v ...]`: the fully resolved configuration.
#include <boost/program_options.hpp>
#include <iostream>
#include <sstream>

#include "algos/real.h"
#include "algos/train_config.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/data_path.h"
#include "common/error.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_config(const Args& args) {
  if (args.empty() || (args[0] != "show" && args[0] != "--help" && args[0] != "-h")) {
    if (!args.empty()) throw InputError("unknown config subcommand '" + args[0] + "' (show)");
    std::cout << "usage: codelevel config show --algo ALGO --env ENV [--set key=value ...]\n";
    return 2;
  }
  po::options_description desc(
      "codelevel config show: print the fully resolved configuration (TOML) of a preset");
  std::string algo, env;
  std::vector<std::string> sets;
  desc.add_options()("help,h", "show this help")("algo", po::value(&algo)->required(),
                                                 "ppo | ppo-m | ppo-noclip | trpo | trpo-plus")(
      "env", po::value(&env)->required(), "env id (codelevel env list)")(
      "set", po::value(&sets)->composing(), "override any key: --set key=value (repeatable)");
  po::variables_map vm;
  po::store(cli::parse_command_line(desc, po::positional_options_description(),
                                    Args(args.begin() + (args[0] == "show"), args.end())),
            vm);
  if (vm.count("help") || args[0] != "show") {
    std::cout << desc << '\n';
    return 0;
  }
  po::notify(vm);
  const TrainConfig c = resolve_config(algo, env, sets);
  std::cout << "# codelevel resolved configuration, hash " << config_hash(c) << "\n"
            << "# code version " << code_version() << " (networks in " << real_precision_name()
            << "; a build option, not a config key)\n"
            << to_toml(c);
  const std::string late = late_keys_at_default(c);
  if (!late.empty()) {
    std::cout << "# late keys at their defaults (left out of the canonical form and the hash):\n";
    std::istringstream lines(late);
    for (std::string line; std::getline(lines, line);) std::cout << "# " << line << "\n";
  }
  return 0;
}

}  // namespace codelevel::cli
