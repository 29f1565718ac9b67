#include "results/results_export.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "common/error.h"
#include "common/file_write_error.h"
#include "results/csv_text.h"
#include "results/run_identity.h"
#include "results/sqlite.h"
#include "results/store.h"
#include "results/store_connection.h"
#include "results/store_lock.h"
#include "results/study.h"
#include "stats/scores.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

// Columns of the exported files, in order (reference/results/README.md).
const std::vector<std::string> kRunColumns = {
    "run_id",           "algo",         "env",    "seed",           "config_hash",
    "numerics_version", "code_version", "status", "failure_reason", "iterations_done",
    "final5",           "max",          "last100"};
const std::vector<std::string> kIterationColumns = {"run_id", "iteration", "env_steps",
                                                    "mean_return", "episodes"};
const std::vector<std::string> kEpisodeColumns = {"run_id", "idx",    "iteration",
                                                  "length", "return", "truncated"};
const std::vector<std::string> kDiagnosticColumns = {"run_id",  "iteration", "batch",
                                                     "mean_kl", "max_kl",    "max_ratio"};
const std::vector<std::string> kMembershipColumns = {"study", "cell", "replicate", "run_id"};
// cpu_seconds is empty for runs trained before store format 3 (not measured); started_at and
// finished_at (UTC, "YYYY-MM-DDTHH:MM:SSZ") are empty where the store has none (runs imported from
// an export without them).
const std::vector<std::string> kTimingColumns = {"run_id", "seconds",    "cpu_seconds",
                                                 "host",   "started_at", "finished_at"};

// The episodes kept per run: the last ones, what the last100 score needs, plus every episode that
// reached the time limit (truncated), so that the standing-still analysis of a report
// (report/standing_agents.h, whose standing episodes are truncated ones) reads the same from the
// exported results as from the store: a few hundred per run.
constexpr int kEpisodesKept = 100;

std::string header(const std::vector<std::string>& cols) { return csv_record(cols); }

std::string score_text(double v) { return std::isnan(v) ? "" : exact_number(v); }

std::string int_text(std::int64_t v) { return std::to_string(v); }

std::string seed_text(std::int64_t stored) {
  return std::to_string(static_cast<std::uint64_t>(stored));
}

}  // namespace

ExportSummary export_results(const std::string& store_path, const std::vector<std::string>& studies,
                             const std::string& out_dir) {
  if (studies.empty()) throw InputError("export: name at least one --study");
  check_output_outside_store(out_dir, store_path);
  check_replaceable_output(out_dir);
  Store store = Store::open_existing(store_path, false);
  const Db& db = store_connection(store);
  ExportSummary summary;

  std::map<std::string, std::string> definitions;  // study -> canonical TOML
  std::string membership = header(kMembershipColumns);
  std::set<std::string> run_ids;
  for (const std::string& name : studies) {
    if (definitions.count(name)) throw InputError("export: study '" + name + "' named twice");
    Stmt d(db, "SELECT definition FROM studies WHERE name = ?");
    d.bind(1, name);
    if (!d.step()) throw InputError("store '" + store_path + "' has no study '" + name + "'");
    definitions[name] = d.text(0);
    Stmt m(db,
           "SELECT m.cell, m.replicate, m.run_id FROM study_runs m JOIN runs r "
           "ON r.run_id = m.run_id WHERE m.study = ? AND r.status IN ('finished', 'failed') "
           "ORDER BY m.cell, m.replicate, m.run_id");
    m.bind(1, name);
    while (m.step()) {
      membership += csv_record({name, m.text(0), int_text(m.int64(1)), m.text(2)});
      run_ids.insert(m.text(2));
    }
  }

  std::string runs = header(kRunColumns), iterations = header(kIterationColumns),
              episodes = header(kEpisodeColumns), diagnostics = header(kDiagnosticColumns),
              timing = header(kTimingColumns);
  std::map<std::string, std::string> configs;  // config hash -> TOML
  Stmt r(db,
         "SELECT algo, env, seed, config_hash, config_toml, numerics_version, code_version, "
         "status, coalesce(failure_reason, ''), iterations_done, coalesce(seconds, 0), "
         "coalesce(host, ''), cpu_seconds, coalesce(started_at, ''), coalesce(finished_at, '') "
         "FROM runs WHERE run_id = ?");
  Stmt it(db,
          "SELECT iteration, env_steps, mean_return, episodes FROM iterations WHERE run_id = ? "
          "ORDER BY iteration");
  Stmt ep(db,
          "SELECT idx, iteration, length, return, truncated, "
          "idx > (SELECT max(idx) FROM episodes WHERE run_id = ?1) - ?2 AS recent FROM episodes "
          "WHERE run_id = ?1 AND (truncated = 1 OR recent) ORDER BY idx");
  Stmt dg(db,
          "SELECT iteration, batch, mean_kl, max_kl, max_ratio FROM diagnostics WHERE run_id = ? "
          "ORDER BY iteration, batch");
  for (const std::string& id : run_ids) {
    r.reset();
    r.bind(1, id);
    if (!r.step()) continue;
    std::vector<double> returns;
    it.reset();
    it.bind(1, id);
    while (it.step()) {
      returns.push_back(it.real(2));
      iterations += csv_record({id, int_text(it.int64(0)), int_text(it.int64(1)),
                                exact_number(it.real(2)), int_text(it.int64(3))});
      ++summary.iterations;
    }
    std::vector<double> last;
    ep.reset();
    ep.bind_all(id, kEpisodesKept);
    while (ep.step()) {
      if (ep.int64(5) != 0) last.push_back(ep.real(3));
      episodes +=
          csv_record({id, int_text(ep.int64(0)), int_text(ep.int64(1)), int_text(ep.int64(2)),
                      exact_number(ep.real(3)), int_text(ep.int64(4))});
    }
    dg.reset();
    dg.bind(1, id);
    while (dg.step()) {
      diagnostics += csv_record({id, int_text(dg.int64(0)), dg.text(1), exact_number(dg.real(2)),
                                 exact_number(dg.real(3)), exact_number(dg.real(4))});
    }
    const std::string hash = r.text(3);
    if (!hash.empty() && !r.text(4).empty()) configs[hash] = r.text(4);
    runs += csv_record(
        {id, r.text(0), r.text(1), seed_text(r.int64(2)), hash, r.text(5), r.text(6), r.text(7),
         r.text(8), int_text(r.int64(9)), score_text(stats::score_final5(returns)),
         score_text(stats::score_max(returns)), score_text(stats::score_last100(last))});
    timing +=
        csv_record({id, exact_number(r.real(10)), r.is_null(12) ? "" : exact_number(r.real(12)),
                    r.text(11), r.text(13), r.text(14)});
    ++summary.runs;
  }

  replace_directory(out_dir, [&](const fs::path& partial) {
    std::error_code ec;
    fs::create_directories(partial / "configs", ec);
    if (ec) throw_write_error((partial / "configs").string(), ec.value());
    for (const auto& [name, text] : definitions) {
      write_text((partial / "studies" / (name + ".toml")).string(), text);
      ++summary.studies;
    }
    for (const auto& [hash, text] : configs) {
      write_text((partial / "configs" / (hash + ".toml")).string(), text);
    }
    write_text((partial / "study_runs.csv").string(), membership);
    write_text((partial / "runs.csv").string(), runs);
    write_text((partial / "timing.csv").string(), timing);
    write_gzip((partial / "iterations.csv.gz").string(), iterations);
    write_gzip((partial / "episodes.csv.gz").string(), episodes);
    write_gzip((partial / "diagnostics.csv.gz").string(), diagnostics);
  });
  return summary;
}

}  // namespace codelevel::results
