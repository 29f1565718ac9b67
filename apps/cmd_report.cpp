// `codelevel report --store FILE --study NAME|PATH.toml [...]`: tables (Markdown, LaTeX, CSV),
// figures and an HTML report of one study's results, compared with the paper; `--check` makes it
// a powered regression check against the paper and/or `--reference-store` (exit 0 consistent
// and powered, 1 regression, 4 inconclusive; report/regression_check.h).
#include <fmt/format.h>
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/atomic_file.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/printable.h"
#include "harness/run_plan.h"
#include "report/figures.h"
#include "report/foreign_standing.h"
#include "report/html_report.h"
#include "report/latex_renderer.h"
#include "report/regression_check.h"
#include "report/report_document.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "report/vocabulary.h"
#include "results/study_results.h"

namespace po = boost::program_options;

namespace codelevel::cli {

namespace {

std::vector<std::string> split_formats(const std::vector<std::string>& given) {
  std::vector<std::string> out;
  for (const std::string& g : given) {
    std::size_t start = 0;
    while (start <= g.size()) {
      const std::size_t comma = g.find(',', start);
      const std::string f = g.substr(start, comma - start);
      if (f != "md" && f != "tex" && f != "csv" && f != "html") {
        throw InputError("unknown --format '" + f + "' (md, tex, csv, html)");
      }
      out.push_back(f);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

// Writes one report file whole (temporary name, then rename; FileWriteError on failure) and says
// so; report.md and report.html get their stored strings' control characters escaped.
void write_text(const std::filesystem::path& p, const std::string& text) {
  const std::string ext = p.extension().string();
  write_file_atomically(p.string(), ext == ".md" || ext == ".html" ? printable_lines(text) : text);
  std::cerr << "report: wrote " << p.string() << "\n";
}

}  // namespace

int run_report(const Args& args) {
  po::options_description desc(
      "codelevel report: tables, figures and an HTML report of a study, compared with the "
      "paper");
  std::string store, study, score, out_dir, reference_store, reference_study,
      ci = "percentile", generator, family_wise = "holm";
  std::vector<std::string> formats;
  int resamples = 1000;
  Seed seed;
  double confidence = 0.95;
  double tolerance = 0.0;
  desc.add_options()("help,h", "show this help")("store", po::value(&store)->required(),
                                                 "result store (SQLite) to read")(
      "study", po::value(&study)->required(),
      "study name (reference/studies/NAME.toml) or a study .toml path")(
      "score", po::value(&score), "per-agent score: final5 | max | last100 (default: the study's)")(
      "format", po::value(&formats)->composing(),
      "md | tex | csv | html (repeatable or comma list; default: md to stdout, all with --out)")(
      "out", po::value(&out_dir),
      "write report.md, report.tex (the whole report), table.tex (the paper-style table), "
      "table.csv, report.html, figures/")(
      "check",
      "regression check of every cell against the paper (published mean and CI) and, with "
      "--reference-store, against the same cell of that store (permutation tests on per-agent "
      "scores, per cell and of all cells together; the paper: Welch); the study's [tolerance] "
      "relative is the smallest difference that counts. Exit status 0: nothing detected and the "
      "check powered (80% power at the tolerance: per cell against the paper, for every cell "
      "shifted together against a store); 1: a regression (a cell or all cells together "
      "inconsistent beyond the tolerance, a diverged run, or all runs failed); 4: nothing "
      "inconsistent but something inconclusive (underpowered, fewer than 2 agents, no reference "
      "cell, or a protocol difference such as another budget). Prints per cell the smallest "
      "difference its agents can detect")(
      "generator", po::value(&generator),
      "the 'report by' label (default: codelevel and this build's commit; the committed reports "
      "of reference/results use 'codelevel', so they do not change with every commit)")(
      "tolerance", po::value(&tolerance),
      "with --check: the relative minimum effect to detect (e.g. 0.15), instead of the study's "
      "[tolerance] relative")(
      "family-wise", po::value(&family_wise)->default_value("holm"),
      "the regression checks (--check and the report section): holm (default: a check's cells are "
      "one family, Holm's step-down keeps "
      "the chance of any false REGRESSION <= 1 - confidence) | none (each cell tested alone)")(
      "reference-study", po::value(&reference_study),
      "with --reference-store: the study of that store whose cells are compared (default: "
      "--study), e.g. table2 for runs of another implementation (codelevel convert)")(
      "reference-store", po::value(&reference_store),
      "with --check: a result store to compare with, cell by cell (its study: "
      "--reference-study)")("resamples", po::value(&resamples)->default_value(1000),
                            "bootstrap resamples (at most 10000000)")(
      "seed", po::value(&seed)->default_value(Seed{}, "0"), "bootstrap seed")(
      "ci", po::value(&ci)->default_value("percentile"), "CI method: percentile | bca")(
      "confidence", po::value(&confidence)->default_value(0.95, "0.95"),
      "CI coverage; the --check test level is 1 - confidence")("no-figures",
                                                               "with --out: skip the figures")(
      "no-render", "with --out: write figure data and gnuplot scripts but do not run gnuplot");
  po::variables_map vm;
  po::store(cli::parse_command_line(desc, po::positional_options_description(), args), vm);
  if (vm.count("help")) {
    std::cout << "usage: codelevel report --store FILE --study NAME|PATH.toml [--score S] "
                 "[--format md|tex|csv|html] [--out DIR] [--check [--reference-store FILE "
                 "[--reference-study S]]]\n"
              << desc
              << "\nexit status 0 = done (with --check: every cell consistent and adequately "
                 "powered), 1 = --check found a regression, 2 = bad input, 4 = --check found "
                 "nothing inconsistent but something inconclusive\n";
    return 0;
  }
  po::notify(vm);
  std::vector<std::string> fmts = split_formats(formats);
  if (out_dir.empty() && fmts.size() > 1) {
    throw InputError("more than one --format needs --out DIR (stdout takes one format)");
  }
  if (fmts.empty()) {
    fmts = out_dir.empty() ? std::vector<std::string>{"md"}
                           : std::vector<std::string>{"md", "tex", "csv", "html"};
  }

  // The option values are checked before the store is read, each error naming its option.
  // A bootstrap keeps every resample's statistic: 10^7 of them per cell is 80 MB and minutes; more
  // ran for hours and exhausted memory instead of failing.
  constexpr int kMaxResamples = 10'000'000;
  if (resamples < 1) throw InputError(fmt::format("--resamples must be >= 1, got {}", resamples));
  if (resamples > kMaxResamples) {
    throw InputError(fmt::format("--resamples must be <= {}, got {}", kMaxResamples, resamples));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError(fmt::format("--confidence must be in (0, 1), got {}", confidence));
  }
  if (vm.count("tolerance") && !(tolerance > 0.0 && std::isfinite(tolerance))) {
    throw InputError(fmt::format("--tolerance must be a positive number, got {}", tolerance));
  }
  if (printable(generator) != generator) {
    throw InputError("--generator '" + printable(generator) +
                     "' holds a control character or invalid UTF-8; it is printed in the report");
  }
  std::error_code out_ec;
  if (!out_dir.empty() && std::filesystem::exists(out_dir, out_ec) &&
      !std::filesystem::is_directory(out_dir, out_ec)) {
    throw InputError("--out '" + out_dir +
                     "' exists and is not a directory; the report writes a directory of files");
  }
  const report::StudyResults results =
      report::load_study_results(store, study, harness::check_config_value);
  report::ReportOptions opt;
  opt.score = stats::parse_score(score.empty() ? results.study.score : score);
  opt.bootstrap.resamples = resamples;
  opt.bootstrap.seed = seed.value;
  opt.bootstrap.confidence = confidence;
  opt.bootstrap.method = stats::parse_ci_method(ci);
  stats::validate(opt.bootstrap);
  opt.store_label = store;
  opt.generator_version = vm.count("generator") ? generator : code_version();
  opt.family_wise = report::parse_family_wise(family_wise);
  if (vm.count("tolerance")) {
    opt.tolerance = tolerance;
  }
  if (!reference_study.empty() && reference_store.empty()) {
    throw InputError("--reference-study is used with --reference-store; add --reference-store");
  }
  if (vm.count("check") && !opt.tolerance && !results.study.tolerance) {
    throw InputError("study '" + results.study.name +
                     "' sets no [tolerance] relative and no --tolerance is given, so --check has "
                     "nothing to test");
  }
  if (vm.count("check") && results.study.paper_table.empty() && reference_store.empty()) {
    throw InputError("study '" + results.study.name +
                     "' names no paper_table and no --reference-store is given, so --check has "
                     "nothing to compare with");
  }
  if (!reference_store.empty() && !vm.count("check")) {
    throw InputError("--reference-store is used by --check; add --check");
  }
  std::optional<report::StudyResults> reference;
  if (!reference_store.empty()) {
    try {
      reference = report::load_study_results(reference_store,
                                             reference_study.empty() ? study : reference_study,
                                             harness::check_config_value);
    } catch (const InputError& e) {
      throw InputError(
          std::string(reference_study.empty() ? "--reference-store: " : "--reference-study: ") +
          e.what());
    }
    opt.reference = &*reference;
    opt.reference_label = reference_store;
  }
  const report::StudyReport rep = report::build_report(results, opt);

  const auto missing = results.missing();
  if (!missing.empty()) {
    std::cerr << "report: " << missing.size() << " of " << results.cells.size()
              << " cells have no finished agents (listed under 'Missing cells')\n";
  }
  if (out_dir.empty()) {
    const std::string& f = fmts[0];
    if (f == "md") std::cout << report::render_markdown(rep);
    if (f == "tex") std::cout << report::render_latex(rep);
    if (f == "csv") std::cout << report::render_csv(rep);
    if (f == "html") std::cout << report::render_html(rep, nullptr);
  } else {
    const std::filesystem::path dir = out_dir;
    std::filesystem::create_directories(dir);
    std::optional<report::FigureSet> figs;
    const bool want = [&](const char* f) {
      return std::find(fmts.begin(), fmts.end(), f) != fmts.end();
    }("html");
    if (!vm.count("no-figures")) {
      report::FigureOptions fo;
      fo.out_dir = (dir / "figures").string();
      fo.run_gnuplot = !vm.count("no-render");
      figs = report::write_figures(rep, fo);
      std::cerr << "report: " << figs->status << "\n";
    }
    for (const std::string& f : fmts) {
      if (f == "md") {
        write_text(dir / "report.md", report::render_markdown(rep, figs ? &*figs : nullptr));
      }
      if (f == "tex") {
        write_text(dir / "table.tex", report::render_latex(rep));
        write_text(dir / "report.tex",
                   report::render_latex(report::build_document(rep, figs ? &*figs : nullptr)));
      }
      if (f == "csv") write_text(dir / "table.csv", report::render_csv(rep));
      if (f == "csv" && rep.attribution) {
        write_text(dir / "effects.csv", report::render_attribution_csv(*rep.attribution));
      }
    }
    if (want) write_text(dir / "report.html", report::render_html(rep, figs ? &*figs : nullptr));
    std::cerr << "report: " << report::summary_line(rep) << "\n";
  }
  if (vm.count("check")) {
    const int status = report::check_exit_status(rep.checks());
    (status == 0 ? std::cout : std::cerr) << report::render_check(rep);
    if (reference) {
      (status == 0 ? std::cout : std::cerr)
          << report::foreign_standing_text(rep.foreign_standings, opt.score);
    }
    return status;
  }
  return 0;
}

}  // namespace codelevel::cli
