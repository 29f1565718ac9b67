// `codelevel export` / `codelevel import`: a store's finished results as text and back
// (format: reference/results/README.md).
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/error.h"
#include "harness/config_reading.h"
#include "harness/run_plan.h"
#include "results/results_export.h"
#include "results/results_import.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_export(const Args& args) {
  po::options_description desc(
      "codelevel export --store S --study NAME [--study NAME2 ...] --out DIR: write the finished\n"
      "and failed runs of the studies as compact text (CSV, gzip) plus their definitions as run;\n"
      "runs shared by several studies are written once. DIR is replaced whole, in one step: it\n"
      "must be missing, empty or an earlier export (and not hold the store). No checkpoints;\n"
      "wall times only in timing.csv. Format: reference/results/README.md");
  std::string store, out;
  std::vector<std::string> studies;
  desc.add_options()("help,h", "show this help")("store", po::value(&store)->required(),
                                                 "result store to read")(
      "study", po::value(&studies)->composing()->required(), "study to export (repeatable)")(
      "out", po::value(&out)->required(), "output directory");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  const results::ExportSummary s = results::export_results(store, studies, out);
  std::printf("exported %d stud%s, %d runs, %d iterations from %s to %s\n", s.studies,
              s.studies == 1 ? "y" : "ies", s.runs, s.iterations, store.c_str(), out.c_str());
  return 0;
}

int run_import(const Args& args) {
  po::options_description desc(
      "codelevel import DIR --into S: load exported results (codelevel export, or runs of\n"
      "another implementation written in the same format) into store S (created if missing).\n"
      "Runs already in S with the same results are left untouched; a conflicting finished copy\n"
      "or study definition aborts the import with nothing written");
  std::string dir, target;
  desc.add_options()("help,h", "show this help")("into", po::value(&target)->required(),
                                                 "target store")(
      "dir", po::value(&dir)->required(), "exported results directory (positional)");
  po::positional_options_description pos;
  pos.add("dir", 1);
  po::variables_map vm;
  if (!parse_or_help(desc, pos, args, vm)) return 0;
  const results::ImportSummary s = results::import_results(dir, target, harness::check_config_value,
                                                           harness::read_config_for_import);
  std::printf(
      "imported %s into %s: %d studies added, %d runs added, %d identical runs untouched, %d "
      "unfinished runs replaced\n",
      dir.c_str(), target.c_str(), s.studies_added, s.runs_added, s.runs_identical,
      s.runs_replaced);
  return 0;
}

}  // namespace codelevel::cli
