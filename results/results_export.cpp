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
// cpu_seconds is empty for runs trained before store format 3 (not measured).
const std::vector<std::string> kTimingColumns = {"run_id", "seconds", "cpu_seconds", "host"};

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

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

ExportSummary export_results(const std::string& store_path, const std::vector<std::string>& studies,
                             const std::string& out_dir) {
  if (studies.empty()) throw InputError("export: name at least one --study");
  if (out_dir.empty()) throw InputError("export: --out must name a directory");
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
         "coalesce(host, ''), cpu_seconds FROM runs WHERE run_id = ?");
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
    timing += csv_record(
        {id, exact_number(r.real(10)), r.is_null(12) ? "" : exact_number(r.real(12)), r.text(11)});
    ++summary.runs;
  }

  replace_directory(out_dir, [&](const fs::path& partial) {
    std::error_code ec;
    fs::create_directories(partial / "configs", ec);
    if (!fs::is_directory(partial / "configs")) {
      throw InputError("export: cannot create '" + (partial / "configs").string() + "'");
    }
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

void replace_directory(const std::string& out_dir,
                       const std::function<void(const fs::path& partial)>& fill) {
  const fs::path out = fs::path(out_dir);
  const fs::path partial = out.string() + ".partial";
  std::error_code ec;
  fs::remove_all(partial, ec);
  fs::create_directories(partial / "studies", ec);
  if (!fs::is_directory(partial / "studies")) {
    throw InputError("cannot create '" + (partial / "studies").string() + "'");
  }
  fill(partial);
  const fs::path old = out.string() + ".old";
  fs::remove_all(old, ec);
  if (fs::exists(out)) fs::rename(out, old);
  fs::rename(partial, out);
  fs::remove_all(old, ec);
}

namespace {

// One run as read from an export.
struct ImportedRun {
  std::string run_id, algo, env, config_hash, numerics_version, code_version, status,
      failure_reason, host, config_toml;
  std::uint64_t seed = 0;
  int iterations_done = 0;
  double seconds = 0.0;
  std::optional<double> cpu_seconds;  // none: not measured
  bool foreign = false;
  std::string owner_study, cell;  // first membership row
  int replicate = 0;
  struct Iteration {
    std::int64_t iteration, env_steps, episodes;
    double mean_return;
  };
  std::vector<Iteration> iterations;
  struct Episode {
    std::int64_t idx, iteration, length, truncated;
    double ret;
  };
  std::vector<Episode> episodes;
  struct Diagnostic {
    std::int64_t iteration;
    std::string batch;
    double mean_kl, max_kl, max_ratio;
  };
  std::vector<Diagnostic> diagnostics;
};

std::string where(const CsvTable& t, std::size_t i) {
  return t.source + ":" + std::to_string(t.lines[i]);
}

std::int64_t int_field(const CsvTable& t, std::size_t i, int col) {
  std::int64_t v = 0;
  if (!parse_integer(t.records[i][col], v)) {
    throw InputError(where(t, i) + ": " + t.header[col] + " '" + t.records[i][col] +
                     "' is not an integer");
  }
  return v;
}

double number_field(const CsvTable& t, std::size_t i, int col) {
  double v = 0;
  if (!parse_exact_number(t.records[i][col], v)) {
    throw InputError(where(t, i) + ": " + t.header[col] + " '" + t.records[i][col] +
                     "' is not a number");
  }
  return v;
}

CsvTable read_table(const fs::path& dir, const std::string& name, bool required) {
  for (const std::string& f : {name + ".gz", name}) {
    if (fs::exists(dir / f))
      return parse_csv(read_maybe_gzip((dir / f).string()), (dir / f).string());
  }
  if (required) throw InputError("results '" + dir.string() + "' lack " + name);
  CsvTable empty;
  return empty;
}

ImportedRun& run_of(std::map<std::string, ImportedRun>& runs, const CsvTable& t, std::size_t i,
                    int col) {
  auto f = runs.find(t.records[i][col]);
  if (f == runs.end()) {
    throw InputError(where(t, i) + ": run '" + t.records[i][col] + "' is not in runs.csv");
  }
  return f->second;
}

}  // namespace

ImportSummary import_results(const std::string& dir_text, const std::string& store_path,
                             const ConfigValueCheck& check) {
  const fs::path dir = dir_text;
  if (!fs::is_directory(dir)) throw InputError("results '" + dir_text + "' is not a directory");

  // Studies.
  std::map<std::string, std::string> definitions;
  if (!fs::is_directory(dir / "studies")) {
    throw InputError("results '" + dir_text + "' have no studies/ directory");
  }
  std::vector<fs::path> study_files;
  for (const auto& e : fs::directory_iterator(dir / "studies")) study_files.push_back(e.path());
  std::sort(study_files.begin(), study_files.end());
  for (const fs::path& f : study_files) {
    if (f.extension() != ".toml") continue;
    const Study s = parse_study(read_maybe_gzip(f.string()), f.string(), check);
    if (s.name != f.stem().string()) {
      throw InputError(f.string() + ": study name '" + s.name + "' differs from the file name");
    }
    definitions[s.name] = study_to_toml(s);
  }
  if (definitions.empty()) throw InputError("results '" + dir_text + "' hold no study");

  // Runs.
  std::map<std::string, ImportedRun> runs;
  const CsvTable rt = read_table(dir, "runs.csv", true);
  const int c_id = rt.column("run_id"), c_algo = rt.column("algo"), c_env = rt.column("env"),
            c_seed = rt.column("seed"), c_num = rt.column("numerics_version"),
            c_status = rt.column("status"), c_done = rt.column("iterations_done"),
            c_hash = rt.column("config_hash", false), c_code = rt.column("code_version", false),
            c_reason = rt.column("failure_reason", false);
  for (std::size_t i = 0; i < rt.records.size(); ++i) {
    const auto& rec = rt.records[i];
    ImportedRun r;
    r.run_id = rec[c_id];
    r.algo = rec[c_algo];
    r.env = rec[c_env];
    r.numerics_version = rec[c_num];
    r.status = rec[c_status];
    r.config_hash = c_hash >= 0 ? rec[c_hash] : "";
    r.code_version = c_code >= 0 && !rec[c_code].empty() ? rec[c_code] : "imported";
    r.failure_reason = c_reason >= 0 ? rec[c_reason] : "";
    if (r.run_id.empty() || r.algo.empty() || r.env.empty() || r.numerics_version.empty()) {
      throw InputError(where(rt, i) + ": run_id, algo, env and numerics_version must be set");
    }
    if (r.status != "finished" && r.status != "failed") {
      throw InputError(where(rt, i) + ": status '" + r.status + "' (must be finished or failed)");
    }
    const std::int64_t done = int_field(rt, i, c_done);
    if (done < 0 || done > 100000000) {
      throw InputError(where(rt, i) + ": iterations_done " + rec[c_done] + " is out of range");
    }
    r.iterations_done = static_cast<int>(done);
    std::uint64_t seed = 0;
    const auto& st = rec[c_seed];
    const auto pr = std::from_chars(st.data(), st.data() + st.size(), seed);
    if (pr.ec != std::errc() || pr.ptr != st.data() + st.size()) {
      throw InputError(where(rt, i) + ": seed '" + st + "' is not an unsigned integer");
    }
    r.seed = seed;
    r.foreign = is_foreign_version(r.numerics_version);
    if (!r.foreign) {
      const fs::path cfg = dir / "configs" / (r.config_hash + ".toml");
      if (r.config_hash.empty() || !fs::exists(cfg)) {
        throw InputError(where(rt, i) + ": run '" + r.run_id + "' has no configuration file " +
                         cfg.string() +
                         " (runs without one must have a numerics_version "
                         "starting with 'foreign')");
      }
      r.config_toml = read_maybe_gzip(cfg.string());
      if (make_run_id(r.config_hash, r.seed, r.numerics_version) != r.run_id) {
        throw InputError(where(rt, i) + ": run id '" + r.run_id +
                         "' does not match its config hash, seed and numerics version");
      }
    }
    if (!runs.emplace(r.run_id, r).second) {
      throw InputError(where(rt, i) + ": run '" + r.run_id + "' is listed twice");
    }
  }

  // Membership.
  struct Member {
    std::string study, cell, run_id;
    std::int64_t replicate;
  };
  std::vector<Member> members;
  const CsvTable mt = read_table(dir, "study_runs.csv", true);
  const int m_study = mt.column("study"), m_cell = mt.column("cell"),
            m_rep = mt.column("replicate"), m_id = mt.column("run_id");
  for (std::size_t i = 0; i < mt.records.size(); ++i) {
    Member m{mt.records[i][m_study], mt.records[i][m_cell], mt.records[i][m_id],
             int_field(mt, i, m_rep)};
    if (!definitions.count(m.study)) {
      throw InputError(where(mt, i) + ": study '" + m.study + "' has no file in studies/");
    }
    ImportedRun& r = run_of(runs, mt, i, m_id);
    if (r.owner_study.empty()) {
      r.owner_study = m.study;
      r.cell = m.cell;
      r.replicate = static_cast<int>(m.replicate);
    }
    members.push_back(m);
  }
  for (const auto& [id, r] : runs) {
    if (r.owner_study.empty())
      throw InputError("run '" + id + "' belongs to no study (study_runs.csv)");
  }

  // Per-iteration rows.
  const CsvTable itt = read_table(dir, "iterations.csv", true);
  const int i_id = itt.column("run_id"), i_it = itt.column("iteration"),
            i_steps = itt.column("env_steps"), i_ret = itt.column("mean_return"),
            i_eps = itt.column("episodes");
  for (std::size_t i = 0; i < itt.records.size(); ++i) {
    ImportedRun& r = run_of(runs, itt, i, i_id);
    const std::int64_t k = int_field(itt, i, i_it);
    if (k != static_cast<std::int64_t>(r.iterations.size())) {
      throw InputError(where(itt, i) + ": run '" + r.run_id + "' iteration " + std::to_string(k) +
                       ", expected " + std::to_string(r.iterations.size()) +
                       " (iterations in order from 0)");
    }
    r.iterations.push_back(
        {k, int_field(itt, i, i_steps), int_field(itt, i, i_eps), number_field(itt, i, i_ret)});
  }
  for (const auto& [id, r] : runs) {
    if (static_cast<int>(r.iterations.size()) != r.iterations_done) {
      throw InputError("run '" + id + "': runs.csv says " + std::to_string(r.iterations_done) +
                       " iterations, iterations.csv has " + std::to_string(r.iterations.size()));
    }
  }
  const CsvTable et = read_table(dir, "episodes.csv", false);
  if (!et.header.empty()) {
    const int e_id = et.column("run_id"), e_idx = et.column("idx"), e_it = et.column("iteration"),
              e_len = et.column("length"), e_ret = et.column("return"),
              e_tr = et.column("truncated");
    for (std::size_t i = 0; i < et.records.size(); ++i) {
      run_of(runs, et, i, e_id)
          .episodes.push_back({int_field(et, i, e_idx), int_field(et, i, e_it),
                               int_field(et, i, e_len), int_field(et, i, e_tr),
                               number_field(et, i, e_ret)});
    }
  }
  const CsvTable dt = read_table(dir, "diagnostics.csv", false);
  if (!dt.header.empty()) {
    const int d_id = dt.column("run_id"), d_it = dt.column("iteration"), d_b = dt.column("batch"),
              d_m = dt.column("mean_kl"), d_x = dt.column("max_kl"), d_r = dt.column("max_ratio");
    for (std::size_t i = 0; i < dt.records.size(); ++i) {
      const std::string& batch = dt.records[i][d_b];
      if (batch != "train" && batch != "heldout") {
        throw InputError(where(dt, i) + ": batch '" + batch + "' (must be train or heldout)");
      }
      run_of(runs, dt, i, d_id)
          .diagnostics.push_back({int_field(dt, i, d_it), batch, number_field(dt, i, d_m),
                                  number_field(dt, i, d_x), number_field(dt, i, d_r)});
    }
  }
  const CsvTable tt = read_table(dir, "timing.csv", false);
  if (!tt.header.empty()) {
    const int t_id = tt.column("run_id"), t_s = tt.column("seconds"),
              t_h = tt.column("host", false), t_c = tt.column("cpu_seconds", false);
    for (std::size_t i = 0; i < tt.records.size(); ++i) {
      ImportedRun& r = run_of(runs, tt, i, t_id);
      r.seconds = number_field(tt, i, t_s);
      if (t_h >= 0) r.host = tt.records[i][t_h];
      if (t_c >= 0 && !tt.records[i][t_c].empty()) r.cpu_seconds = number_field(tt, i, t_c);
    }
  }

  // Everything parsed: write in one transaction.
  std::error_code ec;
  const bool existed = fs::exists(store_path, ec);
  if (existed) Store::validate_file(store_path);
  StoreLock lock(store_path);
  ImportSummary summary;
  try {
    Store store = Store::open_or_create(store_path);
    const Db& db = store_connection(store);
    Transaction tx(db);
    for (const auto& [name, text] : definitions) {
      Stmt s(db, "SELECT definition FROM studies WHERE name = ?");
      s.bind(1, name);
      if (s.step()) {
        if (!same_study_runs(s.text(0), text)) {
          throw InputError("import: study '" + name + "' in '" + store_path +
                           "' has another definition than in '" + dir_text + "'");
        }
        continue;
      }
      Stmt ins(db, "INSERT INTO studies (name, definition, created_at) VALUES (?, ?, ?)");
      ins.bind_all(name, text, utc_now()).run();
      ++summary.studies_added;
    }
    for (const auto& [id, r] : runs) {
      Stmt s(db,
             "SELECT status, coalesce(failure_reason, ''), iterations_done FROM runs "
             "WHERE run_id = ?");
      s.bind(1, id);
      if (s.step()) {
        const std::string status = s.text(0);
        if (status == "finished" || status == "failed") {
          bool same = status == r.status &&
                      s.text(1) == (r.status == "failed" ? r.failure_reason : "") &&
                      s.int64(2) == r.iterations_done;
          Stmt q(db,
                 "SELECT iteration, env_steps, mean_return, episodes FROM iterations "
                 "WHERE run_id = ? ORDER BY iteration");
          q.bind(1, id);
          std::size_t k = 0;
          while (same && q.step()) {
            same = k < r.iterations.size() && q.int64(0) == r.iterations[k].iteration &&
                   q.int64(1) == r.iterations[k].env_steps &&
                   same_bits(q.real(2), r.iterations[k].mean_return) &&
                   q.int64(3) == r.iterations[k].episodes;
            ++k;
          }
          if (!same || k != r.iterations.size()) {
            throw InputError("import: run '" + id + "' in '" + dir_text + "' conflicts with its " +
                             status + " copy in '" + store_path + "' (nothing was imported)");
          }
          ++summary.runs_identical;
          continue;
        }
        for (const char* table : {"iterations", "diagnostics", "episodes"}) {
          Stmt d(db, std::string("DELETE FROM ") + table + " WHERE run_id = ?");
          d.bind(1, id).run();
        }
        Stmt d(db, "DELETE FROM runs WHERE run_id = ?");
        d.bind(1, id).run();
        ++summary.runs_replaced;
      } else {
        ++summary.runs_added;
      }
      Stmt ins(db,
               "INSERT INTO runs (run_id, study, cell, replicate, algo, env, seed, config_hash, "
               "config_toml, code_version, numerics_version, status, failure_reason, host, "
               "seconds, iterations_done, cpu_seconds) "
               "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
      ins.bind_all(id, r.owner_study, r.cell, r.replicate, r.algo, r.env,
                   static_cast<std::int64_t>(r.seed), r.config_hash, r.config_toml, r.code_version,
                   r.numerics_version, r.status);
      if (r.status == "failed") {
        ins.bind(13, r.failure_reason);
      } else {
        ins.bind_null(13);
      }
      ins.bind(14, r.host.empty() ? std::string("imported") : r.host)
          .bind(15, r.seconds)
          .bind(16, r.iterations_done)
          .bind(17, r.cpu_seconds)
          .run();
      Stmt it(db,
              "INSERT INTO iterations (run_id, iteration, env_steps, mean_return, episodes) "
              "VALUES (?, ?, ?, ?, ?)");
      for (const auto& x : r.iterations) {
        it.reset();
        it.bind_all(id, x.iteration, x.env_steps, x.mean_return, x.episodes).run();
      }
      Stmt ep(db,
              "INSERT INTO episodes (run_id, idx, iteration, length, return, truncated) "
              "VALUES (?, ?, ?, ?, ?, ?)");
      for (const auto& x : r.episodes) {
        ep.reset();
        ep.bind_all(id, x.idx, x.iteration, x.length, x.ret, x.truncated).run();
      }
      Stmt dg(db,
              "INSERT INTO diagnostics (run_id, iteration, batch, mean_kl, max_kl, max_ratio) "
              "VALUES (?, ?, ?, ?, ?, ?)");
      for (const auto& x : r.diagnostics) {
        dg.reset();
        dg.bind_all(id, x.iteration, x.batch, x.mean_kl, x.max_kl, x.max_ratio).run();
      }
    }
    Stmt m(db,
           "INSERT OR IGNORE INTO study_runs (study, run_id, cell, replicate) VALUES (?, ?, ?, ?)");
    for (const Member& x : members) {
      m.reset();
      m.bind_all(x.study, x.run_id, x.cell, x.replicate).run();
    }
    tx.commit();
  } catch (...) {
    if (!existed) {
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(store_path + suffix, ec);
    }
    throw;
  }
  return summary;
}

}  // namespace codelevel::results
