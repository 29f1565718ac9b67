// `codelevel merge`: combines result stores (e.g. Slurm shard stores) into one.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "harness/config_reading.h"
#include "harness/run_plan.h"
#include "results/merge.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_merge(const Args& args) {
  po::options_description desc(
      "codelevel merge STORE... --into TARGET: copy every study and run of the source stores\n"
      "into TARGET (created if missing). Duplicate runs must have identical results; a\n"
      "conflicting duplicate aborts the merge and leaves TARGET unchanged");
  std::vector<std::string> sources;
  std::string target;
  desc.add_options()("help,h", "show this help")("into", po::value(&target)->required(),
                                                 "target store")(
      "sources", po::value(&sources)->composing(), "source stores (positional)");
  po::positional_options_description pos;
  pos.add("sources", -1);
  po::variables_map vm;
  if (!parse_or_help(desc, pos, args, vm)) return 0;
  const results::MergeSummary s = results::merge_stores(
      sources, target, harness::check_config_value, harness::read_config_for_import);
  std::printf(
      "merged %d store(s) into %s: %d runs copied, %d identical duplicates, %d unfinished "
      "runs replaced, %d unfinished copies skipped\n",
      s.sources, target.c_str(), s.runs_copied, s.runs_identical, s.runs_replaced, s.runs_skipped);
  return 0;
}

}  // namespace codelevel::cli
