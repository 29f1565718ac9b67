// The codelevel subcommands. Each takes the arguments after its name and returns the exit code;
// bad input throws InputError (printed by main as one line, exit status 2).
#pragma once

#include <string>
#include <vector>

namespace codelevel::cli {

using Args = std::vector<std::string>;

// `codelevel env list|replay ...`
int run_env(const Args& args);

// `codelevel config show ...`
int run_config(const Args& args);

// `codelevel train ...`
int run_train(const Args& args);

// `codelevel bench physics-limit|micro|peer ...`
int run_bench(const Args& args);

// `codelevel report --store FILE --study NAME ...`
int run_report(const Args& args);

// `codelevel sweep --study NAME ...`
int run_sweep(const Args& args);

// `codelevel status --store FILE ...`
int run_status(const Args& args);

// `codelevel slurm --study NAME --shards N ...`
int run_slurm(const Args& args);

// `codelevel merge STORE... --into TARGET`
int run_merge(const Args& args);

// codelevel export: a store's finished runs as text.
int run_export(const Args& args);

// codelevel export-scores: a study's per-agent scores and curves in the ecosystem's shapes.
int run_export_scores(const Args& args);

// codelevel import: exported runs into a store.
int run_import(const Args& args);

// codelevel convert: another implementation's episode logs as a results directory.
int run_convert(const Args& args);

// `codelevel numerics verify ...`
int run_numerics(const Args& args);

// codelevel version: the commit and the numerics version of this build.
int run_version(const Args& args);

}  // namespace codelevel::cli
