// The codelevel command: dispatches to subcommands.
#include <algorithm>
#include <boost/program_options/errors.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <string>

#include "apps/commands.h"
#include "common/allocator.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/printable.h"

namespace {

struct Command {
  std::function<int(const codelevel::cli::Args&)> run;
  const char* summary;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"env", {codelevel::cli::run_env, "list tasks, replay an action sequence to CSV"}},
      {"config", {codelevel::cli::run_config, "show the resolved configuration of a preset"}},
      {"train", {codelevel::cli::run_train, "train one agent, write per-iteration metrics"}},
      {"sweep", {codelevel::cli::run_sweep, "train every agent of a study into a result store"}},
      {"status", {codelevel::cli::run_status, "progress per cell of the studies in a store"}},
      {"slurm", {codelevel::cli::run_slurm, "write a Slurm array job running a study's shards"}},
      {"export", {codelevel::cli::run_export, "write a store's finished runs as text (CSV)"}},
      {"export-scores",
       {codelevel::cli::run_export_scores,
        "per-agent scores for rliable (JSON, CSV) and long-format learning curves"}},
      {"import", {codelevel::cli::run_import, "load exported runs into a store"}},
      {"convert",
       {codelevel::cli::run_convert, "another implementation's episode logs as importable runs"}},
      {"merge", {codelevel::cli::run_merge, "combine result stores (e.g. Slurm shards)"}},
      {"bench", {codelevel::cli::run_bench, "physics-limit ratio, micro-benchmarks, PyTorch peer"}},
      {"report", {codelevel::cli::run_report, "tables, figures, HTML of a study vs the paper"}},
      {"numerics",
       {codelevel::cli::run_numerics,
        "prove a new numerics version bit-identical on stored runs, record it"}},
      {"version",
       {codelevel::cli::run_version, "the commit and the numerics version of this build"}},
  };
  return table;
}

void print_usage() {
  std::printf("codelevel %s: PPO/TRPO code-level optimization reproducibility suite\n\n",
              codelevel::code_version());
  std::printf("usage: codelevel <command> [options]   (codelevel <command> --help)\n\ncommands:\n");
  // The summaries start in one column, after the longest command name (export-scores).
  std::size_t width = 0;
  for (const auto& [name, cmd] : commands()) width = std::max(width, name.size());
  for (const auto& [name, cmd] : commands()) {
    std::printf("  %-*s %s\n", static_cast<int>(width), name.c_str(), cmd.summary);
  }
}

}  // namespace

int main(int argc, char** argv) {
  codelevel::keep_large_allocations_on_heap();
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, reported as an error (exit 1),
  // instead of the default SIGXFSZ killing the process without a message.
  std::signal(SIGXFSZ, SIG_IGN);
  if (argc < 2) {
    print_usage();
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage();
    return 0;
  }
  if (name == "--version") {
    std::printf("codelevel %s\n", codelevel::code_version());
    return 0;
  }
  auto it = commands().find(name);
  if (it == commands().end()) {
    std::fprintf(stderr, "codelevel: error: unknown command '%s' (see codelevel --help)\n",
                 codelevel::printable(name).c_str());
    return 2;
  }
  // One line per error, whatever the message echoes (file contents, stored strings, arguments):
  // its control characters are escaped (common/printable.h).
  const auto print_error = [&](const char* what) {
    std::fprintf(stderr, "codelevel %s: error: %s\n", name.c_str(),
                 codelevel::printable(what).c_str());
  };
  try {
    const int status = it->second.run(codelevel::cli::Args(argv + 2, argv + argc));
    // What went to standard output (a report, a CSV, a job script) is checked like any file.
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      print_error((std::string("cannot write standard output: ") + std::strerror(errno)).c_str());
      return 1;
    }
    return status;
  } catch (const codelevel::InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const boost::program_options::error& e) {
    print_error(e.what());
    return 2;
  } catch (const std::exception& e) {
    // FileWriteError (disk full, ulimit -f, I/O error), StoreError, bad_alloc: the machine failed.
    print_error(e.what());
    return 1;
  }
}
