#include "results/results_import.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <tuple>

#include <toml++/toml.h>

#include "common/error.h"
#include "results/cell.h"
#include "results/cell_versions.h"
#include "results/config_cell.h"
#include "results/csv_text.h"
#include "results/imported_run.h"
#include "results/plain_text.h"
#include "results/real_text.h"
#include "results/results_dir.h"
#include "results/results_names.h"
#include "results/run_identity.h"
#include "results/run_status.h"
#include "results/sqlite.h"
#include "results/store.h"
#include "results/store_connection.h"
#include "results/store_lock.h"
#include "results/study.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

// The most a configuration file may hold once decompressed: our configurations are about 1 KB, so
// 1 MiB bounds what thousands of them can take (read_maybe_gzip's own bound is per file, 256 MiB).
constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

// A value as a message shows it: quoted, control characters and bytes that are not UTF-8 escaped.
std::string q(const std::string& text) { return "'" + escaped_text(text) + "'"; }

std::string where(const CsvTable& t, std::size_t i) {
  return escaped_text(t.source) + ":" + std::to_string(t.lines[i]);
}

// Field `col` of record `i` as an integer in [lo, hi].
std::int64_t int_field(const CsvTable& t, std::size_t i, int col, std::int64_t lo = 0,
                       std::int64_t hi = INT_MAX) {
  std::int64_t v = 0;
  const std::string& text = t.records[i][col];
  if (!parse_integer(text, v)) {
    throw InputError(where(t, i) + ": " + t.header[col] + " " + q(text) + " is not an integer");
  }
  if (v < lo || v > hi) {
    throw InputError(where(t, i) + ": " + t.header[col] + " " + text + " is out of range [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

// Field `col` of record `i` as a double (inf, -inf and nan included).
double number_field(const CsvTable& t, std::size_t i, int col) {
  double v = 0;
  if (!parse_exact_number(t.records[i][col], v)) {
    throw InputError(where(t, i) + ": " + t.header[col] + " " + q(t.records[i][col]) +
                     " is not a number");
  }
  return v;
}

// Field `col` of record `i` as a finite time in seconds (>= 0).
double seconds_field(const CsvTable& t, std::size_t i, int col) {
  const double v = number_field(t, i, col);
  if (!std::isfinite(v) || v < 0) {
    throw InputError(where(t, i) + ": " + t.header[col] + " " + q(t.records[i][col]) +
                     " is not a time in seconds (finite, >= 0)");
  }
  return v;
}

// Field `col` of record `i` as a UTC time as the store writes it, "YYYY-MM-DDTHH:MM:SSZ" (digits
// and ranges checked), or "" if empty.
std::string utc_time_field(const CsvTable& t, std::size_t i, int col) {
  const std::string& v = t.records[i][col];
  if (v.empty()) return v;
  static constexpr char kShape[] = "dddd-dd-ddTdd:dd:ddZ";
  bool ok = v.size() == sizeof kShape - 1;
  for (std::size_t k = 0; ok && k < v.size(); ++k) {
    ok = kShape[k] == 'd' ? std::isdigit(static_cast<unsigned char>(v[k])) != 0 : v[k] == kShape[k];
  }
  const auto num = [&](std::size_t at, std::size_t n) { return std::stoi(v.substr(at, n)); };
  ok = ok && num(5, 2) >= 1 && num(5, 2) <= 12 && num(8, 2) >= 1 && num(8, 2) <= 31 &&
       num(11, 2) <= 23 && num(14, 2) <= 59 && num(17, 2) <= 60;
  if (!ok) {
    throw InputError(where(t, i) + ": " + t.header[col] + " " + q(v) +
                     " is not a UTC time YYYY-MM-DDTHH:MM:SSZ");
  }
  return v;
}

// Reads table `name` of the directory; every header and field must be plain text.
CsvTable read_table(const ResultsDir& dir, const std::string& name, bool required) {
  const auto path = dir.table(name);
  if (!path) {
    if (required) throw InputError("results " + q(dir.path().string()) + " lack " + name);
    return CsvTable{};
  }
  CsvTable t = parse_csv(read_maybe_gzip(path->string()), path->string());
  for (const std::string& h : t.header) {
    if (const std::string p = plain_text_problem(h); !p.empty()) {
      throw InputError(escaped_text(t.source) + ":1: the header " + q(h) + " " + p);
    }
  }
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    for (std::size_t c = 0; c < t.header.size(); ++c) {
      if (const std::string p = plain_text_problem(t.records[i][c]); !p.empty()) {
        throw InputError(where(t, i) + ": " + t.header[c] + " " + q(t.records[i][c]) + " " + p);
      }
    }
  }
  return t;
}

// Throws InputError naming `source` and the line if a key or string of `node` is not plain text
// (strings may span lines: sweep accepts a description with a line feed).
void check_plain_toml(const toml::node& node, const std::string& source, const std::string& key) {
  const auto fail = [&](const std::string& what, const std::string& problem) {
    throw InputError(escaped_text(source) + ":" + std::to_string(node.source().begin.line) + ": " +
                     what + " " + problem);
  };
  if (const auto* s = node.as_string()) {
    if (const std::string p = plain_text_problem(s->get(), true); !p.empty()) {
      fail("the value of " + q(key) + " " + q(s->get()), p);
    }
  } else if (const auto* t = node.as_table()) {
    for (const auto& [k, v] : *t) {
      const std::string name(k.str());
      if (const std::string p = plain_text_problem(name); !p.empty()) fail("the key " + q(name), p);
      check_plain_toml(v, source, name);
    }
  } else if (const auto* a = node.as_array()) {
    for (const auto& v : *a) check_plain_toml(v, source, key);
  }
}

ImportedRun& run_of(std::map<std::string, ImportedRun>& runs, const CsvTable& t, std::size_t i,
                    int col) {
  auto f = runs.find(t.records[i][col]);
  if (f == runs.end()) {
    throw InputError(where(t, i) + ": run " + q(t.records[i][col]) + " is not in runs.csv");
  }
  return f->second;
}

// One row of study_runs.csv.
struct Member {
  std::string study, cell, run_id;
  std::int64_t replicate;
  std::string source;  // file:line
};

// A study of the directory.
struct ImportedStudy {
  Study study;
  std::string definition;             // canonical TOML
  std::map<std::string, Cell> cells;  // cell_string -> cell
};

// Reads and checks DIR/studies/*.toml.
std::map<std::string, ImportedStudy> read_studies(const ResultsDir& dir,
                                                  const ConfigValueCheck& check) {
  std::map<std::string, ImportedStudy> studies;
  for (const fs::path& f : dir.files_in("studies", ".toml")) {
    const std::string text = read_maybe_gzip(f.string());
    ImportedStudy s;
    try {
      s.study = parse_study(text, f.string(), check);
    } catch (const InputError& e) {  // its messages quote values as they are
      throw InputError(escaped_text(e.what()));
    }
    check_plain_toml(toml::parse(text, f.string()), f.string(), "");
    if (!is_study_name(s.study.name)) {
      throw InputError(escaped_text(f.string()) + ": study name " + q(s.study.name) +
                       " (letters, digits, '-', '_' and '.', not starting with '.')");
    }
    if (s.study.name != f.stem().string()) {
      throw InputError(escaped_text(f.string()) + ": study name " + q(s.study.name) +
                       " differs from the file name");
    }
    s.definition = study_to_toml(s.study);
    for (const Cell& c : study_cells(s.study)) s.cells.emplace(cell_string(c), c);
    studies.emplace(s.study.name, std::move(s));
  }
  if (studies.empty()) throw InputError("results " + q(dir.path().string()) + " hold no study");
  return studies;
}

// Reads and checks runs.csv and the configurations of our runs.
std::map<std::string, ImportedRun> read_runs(const ResultsDir& dir,
                                             std::map<std::string, RunConfig>& configs,
                                             const ConfigReader& reader) {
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
    r.source = where(rt, i);
    r.run_id = rec[c_id];
    r.algo = rec[c_algo];
    r.env = rec[c_env];
    r.numerics_version = rec[c_num];
    r.status = rec[c_status];
    r.config_hash = c_hash >= 0 ? rec[c_hash] : "";
    r.code_version = c_code >= 0 && !rec[c_code].empty() ? rec[c_code] : "imported";
    r.failure_reason = c_reason >= 0 ? rec[c_reason] : "";
    if (r.run_id.empty() || r.algo.empty() || r.env.empty() || r.numerics_version.empty()) {
      throw InputError(r.source + ": run_id, algo, env and numerics_version must be set");
    }
    if (!is_terminal(r.status)) {
      throw InputError(r.source + ": status " + q(r.status) + " (must be finished or failed)");
    }
    r.iterations_done = static_cast<int>(int_field(rt, i, c_done, 0, 100000000));
    const auto& st = rec[c_seed];
    const auto pr = std::from_chars(st.data(), st.data() + st.size(), r.seed);
    if (st.empty() || pr.ec != std::errc() || pr.ptr != st.data() + st.size()) {
      throw InputError(r.source + ": seed " + q(st) + " is not an unsigned integer");
    }
    r.foreign = is_foreign_version(r.numerics_version);
    if (r.foreign) {
      if (has_our_run_id_shape(r.run_id)) {
        throw InputError(r.source + ": foreign run " + q(r.run_id) +
                         " has the form of our run ids (<config hash>-<seed>-<numerics version>); "
                         "a foreign run needs an id of its own");
      }
      if (!r.config_hash.empty()) {
        throw InputError(r.source + ": foreign run " + q(r.run_id) + " has a config_hash " +
                         q(r.config_hash) + " (foreign runs have none)");
      }
    } else {
      if (!is_config_hash(r.config_hash)) {
        throw InputError(r.source + ": run " + q(r.run_id) + ": config_hash " + q(r.config_hash) +
                         " is not a config hash (16 lowercase hex digits; runs without one must "
                         "have a numerics_version starting with 'foreign')");
      }
      if (!is_numerics_version_name(r.numerics_version)) {
        throw InputError(r.source + ": numerics_version " + q(r.numerics_version) +
                         " (letters, digits, '+', '-', '_', '.'; or starting with 'foreign')");
      }
      if (make_run_id(r.config_hash, r.seed, r.numerics_version) != r.run_id) {
        throw InputError(r.source + ": run id " + q(r.run_id) +
                         " does not match its config hash, seed and numerics version");
      }
      auto found = configs.find(r.config_hash);
      if (found == configs.end()) {
        const auto cfg = dir.file(fs::path("configs") / (r.config_hash + ".toml"));
        if (!cfg) {
          throw InputError(
              r.source + ": run " + q(r.run_id) + " has no configuration file " +
              escaped_text((dir.path() / "configs" / (r.config_hash + ".toml")).string()));
        }
        found = configs
                    .emplace(r.config_hash,
                             check_run_config(read_maybe_gzip(cfg->string(), kMaxConfigBytes),
                                              r.config_hash, cfg->string(), reader))
                    .first;
      }
      const RunConfig& c = found->second;
      if (c.algo != r.algo || c.env != r.env) {
        throw InputError(r.source + ": run " + q(r.run_id) + " is " + q(r.algo) + " on " +
                         q(r.env) + ", its configuration configs/" + r.config_hash + ".toml " +
                         q(c.algo) + " on " + q(c.env));
      }
      r.config_toml = c.text;
    }
    if (!runs.emplace(r.run_id, r).second) {
      throw InputError(r.source + ": run " + q(r.run_id) + " is listed twice");
    }
  }
  return runs;
}

// Reads study_runs.csv and checks each row against its study and run: a cell of the study, a
// replicate below its agents, at most one run per replicate, our seed derivation, and that our
// run's configuration is the cell's.
std::vector<Member> read_members(const ResultsDir& dir,
                                 const std::map<std::string, ImportedStudy>& studies,
                                 std::map<std::string, ImportedRun>& runs,
                                 const std::map<std::string, RunConfig>& configs) {
  std::vector<Member> members;
  const CsvTable mt = read_table(dir, "study_runs.csv", true);
  const int m_study = mt.column("study"), m_cell = mt.column("cell"),
            m_rep = mt.column("replicate"), m_id = mt.column("run_id");
  std::set<std::pair<std::string, std::string>> listed;  // (study, run_id)
  for (std::size_t i = 0; i < mt.records.size(); ++i) {
    Member m{mt.records[i][m_study], mt.records[i][m_cell], mt.records[i][m_id], 0, where(mt, i)};
    const auto s = studies.find(m.study);
    if (s == studies.end()) {
      throw InputError(m.source + ": study " + q(m.study) + " has no file in studies/");
    }
    if (!s->second.cells.count(m.cell)) {
      throw InputError(m.source + ": cell " + q(m.cell) + " is not a cell of study " + q(m.study));
    }
    m.replicate = int_field(mt, i, m_rep, 0, s->second.study.agents - 1);
    ImportedRun& r = run_of(runs, mt, i, m_id);
    if (!listed.emplace(m.study, m.run_id).second) {
      throw InputError(m.source + ": run " + q(m.run_id) + " is listed twice in study " +
                       q(m.study));
    }
    if (!r.foreign && agent_seed(r.config_hash, static_cast<int>(m.replicate)) != r.seed) {
      throw InputError(m.source + ": run " + q(m.run_id) + " has seed " + std::to_string(r.seed) +
                       ", replicate " + std::to_string(m.replicate) + " of its configuration " +
                       "has seed " +
                       std::to_string(agent_seed(r.config_hash, static_cast<int>(m.replicate))));
    }
    if (r.owner_study.empty()) {
      r.owner_study = m.study;
      r.cell = m.cell;
      r.replicate = static_cast<int>(m.replicate);
    }
    members.push_back(m);
  }
  for (const auto& [id, r] : runs) {
    if (r.owner_study.empty()) {
      throw InputError(r.source + ": run " + q(id) + " belongs to no study (study_runs.csv)");
    }
  }
  // Our runs: the configuration must be the cell's, and one cell one configuration.
  for (const auto& [name, s] : studies) {
    std::set<const RunConfig*> study_configs;
    for (const Member& m : members) {
      const ImportedRun& r = runs.at(m.run_id);
      if (m.study == name && !r.foreign) study_configs.insert(&configs.at(r.config_hash));
    }
    const StudyCellFit fit(s.study, {study_configs.begin(), study_configs.end()});
    std::map<std::string, std::string> hash_of_cell, cell_of_hash;
    for (const Member& m : members) {
      const ImportedRun& r = runs.at(m.run_id);
      if (m.study != name || r.foreign) continue;
      const std::string why = fit.mismatch(configs.at(r.config_hash), s.cells.at(m.cell));
      if (!why.empty()) {
        throw InputError(m.source + ": run " + q(m.run_id) + " is not cell " + q(m.cell) +
                         " of study " + q(name) + ": " + why);
      }
      const auto [h, new_cell] = hash_of_cell.emplace(m.cell, r.config_hash);
      const auto [c, new_hash] = cell_of_hash.emplace(r.config_hash, m.cell);
      if (h->second != r.config_hash || c->second != m.cell) {
        throw InputError(m.source + ": run " + q(m.run_id) + " of cell " + q(m.cell) +
                         " has configuration " + r.config_hash + "; study " + q(name) +
                         " lists configuration " + h->second + " as cell " + q(m.cell) +
                         " and configuration " + r.config_hash + " as cell " + q(c->second));
      }
    }
  }
  return members;
}

// Reads iterations.csv, episodes.csv, diagnostics.csv and timing.csv into `runs`.
void read_rows(const ResultsDir& dir, std::map<std::string, ImportedRun>& runs) {
  const CsvTable itt = read_table(dir, "iterations.csv", true);
  const int i_id = itt.column("run_id"), i_it = itt.column("iteration"),
            i_steps = itt.column("env_steps"), i_ret = itt.column("mean_return"),
            i_eps = itt.column("episodes");
  for (std::size_t i = 0; i < itt.records.size(); ++i) {
    ImportedRun& r = run_of(runs, itt, i, i_id);
    const std::int64_t k = int_field(itt, i, i_it, 0, INT64_MAX);
    if (k != static_cast<std::int64_t>(r.iterations.size())) {
      throw InputError(where(itt, i) + ": run " + q(r.run_id) + " iteration " + std::to_string(k) +
                       ", expected " + std::to_string(r.iterations.size()) +
                       " (iterations in order from 0)");
    }
    r.iterations.push_back({k, int_field(itt, i, i_steps, 0, INT64_MAX), int_field(itt, i, i_eps),
                            number_field(itt, i, i_ret)});
  }
  for (const auto& [id, r] : runs) {
    if (static_cast<int>(r.iterations.size()) != r.iterations_done) {
      throw InputError(r.source + ": run " + q(id) + ": runs.csv says " +
                       std::to_string(r.iterations_done) + " iterations, iterations.csv has " +
                       std::to_string(r.iterations.size()));
    }
  }
  const CsvTable et = read_table(dir, "episodes.csv", false);
  if (!et.header.empty()) {
    const int e_id = et.column("run_id"), e_idx = et.column("idx"), e_it = et.column("iteration"),
              e_len = et.column("length"), e_ret = et.column("return"),
              e_tr = et.column("truncated");
    std::map<std::string, std::map<std::int64_t, std::size_t>> seen;  // run -> idx -> record
    for (std::size_t i = 0; i < et.records.size(); ++i) {
      ImportedRun& r = run_of(runs, et, i, e_id);
      const std::int64_t idx = int_field(et, i, e_idx);
      const auto [at, added] = seen[r.run_id].emplace(idx, i);
      if (!added) {
        throw InputError(where(et, i) + ": run " + q(r.run_id) + " episode " + std::to_string(idx) +
                         " is listed twice (also line " + std::to_string(et.lines[at->second]) +
                         ")");
      }
      r.episodes.push_back({idx, int_field(et, i, e_it, 0, r.iterations_done - 1),
                            int_field(et, i, e_len), int_field(et, i, e_tr, 0, 1),
                            number_field(et, i, e_ret)});
    }
    for (auto& [id, r] : runs) {
      std::sort(r.episodes.begin(), r.episodes.end(),
                [](const auto& a, const auto& b) { return a.idx < b.idx; });
    }
  }
  const CsvTable dt = read_table(dir, "diagnostics.csv", false);
  if (!dt.header.empty()) {
    const int d_id = dt.column("run_id"), d_it = dt.column("iteration"), d_b = dt.column("batch"),
              d_m = dt.column("mean_kl"), d_x = dt.column("max_kl"), d_r = dt.column("max_ratio");
    std::map<std::tuple<std::string, std::int64_t, std::string>, std::size_t> seen;
    for (std::size_t i = 0; i < dt.records.size(); ++i) {
      const std::string& batch = dt.records[i][d_b];
      if (batch != "train" && batch != "heldout") {
        throw InputError(where(dt, i) + ": batch " + q(batch) + " (must be train or heldout)");
      }
      ImportedRun& r = run_of(runs, dt, i, d_id);
      const std::int64_t k = int_field(dt, i, d_it, 0, r.iterations_done - 1);
      const auto [at, added] = seen.emplace(std::make_tuple(r.run_id, k, batch), i);
      if (!added) {
        throw InputError(where(dt, i) + ": run " + q(r.run_id) + " has two " + batch +
                         " diagnostics of iteration " + std::to_string(k) + " (also line " +
                         std::to_string(dt.lines[at->second]) + ")");
      }
      r.diagnostics.push_back(
          {k, batch, number_field(dt, i, d_m), number_field(dt, i, d_x), number_field(dt, i, d_r)});
    }
    for (auto& [id, r] : runs) {
      std::sort(r.diagnostics.begin(), r.diagnostics.end(), [](const auto& a, const auto& b) {
        return std::tie(a.iteration, a.batch) < std::tie(b.iteration, b.batch);
      });
    }
  }
  const CsvTable tt = read_table(dir, "timing.csv", false);
  if (!tt.header.empty()) {
    const int t_id = tt.column("run_id"), t_s = tt.column("seconds"),
              t_h = tt.column("host", false), t_c = tt.column("cpu_seconds", false),
              t_start = tt.column("started_at", false), t_end = tt.column("finished_at", false);
    std::set<std::string> timed;
    for (std::size_t i = 0; i < tt.records.size(); ++i) {
      ImportedRun& r = run_of(runs, tt, i, t_id);
      if (!timed.insert(r.run_id).second) {
        throw InputError(where(tt, i) + ": run " + q(r.run_id) + " is timed twice");
      }
      r.seconds = seconds_field(tt, i, t_s);
      if (t_h >= 0) r.host = tt.records[i][t_h];
      if (t_c >= 0 && !tt.records[i][t_c].empty()) r.cpu_seconds = seconds_field(tt, i, t_c);
      if (t_start >= 0) r.started_at = utc_time_field(tt, i, t_start);
      if (t_end >= 0) r.finished_at = utc_time_field(tt, i, t_end);
      if (!r.started_at.empty() && !r.finished_at.empty() && r.finished_at < r.started_at) {
        throw InputError(where(tt, i) + ": run " + q(r.run_id) + " finished at " + r.finished_at +
                         ", before it started at " + r.started_at);
      }
    }
  }
}

// "INSERT INTO <table> (<columns>) VALUES (?, ...)": one parameter per name in `columns`
// (comma-separated).
std::string insert_sql(const std::string& table, const std::string& columns) {
  std::string marks = "?";
  for (const char c : columns) {
    if (c == ',') marks += ", ?";
  }
  return "INSERT INTO " + table + " (" + columns + ") VALUES (" + marks + ")";
}

// Runs the insert `sql` once per element of `rows` (rows of run `run_id`), its parameters bound
// by `bind(stmt, run_id, row)`.
template <typename Row>
void insert_each(const Db& db, const std::string& sql, const std::string& run_id,
                 const std::vector<Row>& rows,
                 void (*bind)(Stmt&, const std::string&, const Row&)) {
  Stmt s(db, sql);
  for (const Row& x : rows) {
    s.reset();
    bind(s, run_id, x);
    s.run();
  }
}

// Binds one iteration of run `id` to the insert into iterations.
void bind_iteration(Stmt& s, const std::string& id, const ImportedRun::Iteration& x) {
  s.bind_all(id, x.iteration, x.env_steps);
  bind_real(s, 4, x.mean_return);
  s.bind(5, x.episodes);
}

// Binds one episode of run `id` to the insert into episodes.
void bind_episode(Stmt& s, const std::string& id, const ImportedRun::Episode& x) {
  s.bind_all(id, x.idx, x.iteration, x.length);
  bind_real(s, 5, x.ret);
  s.bind(6, x.truncated);
}

// Binds one diagnostics batch of run `id` to the insert into diagnostics.
void bind_diagnostic(Stmt& s, const std::string& id, const ImportedRun::Diagnostic& x) {
  s.bind_all(id, x.iteration, x.batch);
  bind_real(s, 4, x.mean_kl);
  bind_real(s, 5, x.max_kl);
  bind_real(s, 6, x.max_ratio);
}

// Writes `r` as a new run of the store.
void insert_run(const Db& db, const ImportedRun& r) {
  Stmt ins(db,
           "INSERT INTO runs (run_id, study, cell, replicate, algo, env, seed, config_hash, "
           "config_toml, code_version, numerics_version, status, failure_reason, host, "
           "seconds, iterations_done, cpu_seconds, started_at, finished_at) "
           "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  ins.bind_all(r.run_id, r.owner_study, r.cell, r.replicate, r.algo, r.env,
               static_cast<std::int64_t>(r.seed), r.config_hash, r.config_toml, r.code_version,
               r.numerics_version, r.status);
  if (is_status(r.status, RunStatus::kFailed)) {
    ins.bind(13, r.failure_reason);
  } else {
    ins.bind_null(13);
  }
  ins.bind(14, r.host.empty() ? std::string("imported") : r.host)
      .bind(15, r.seconds)
      .bind(16, r.iterations_done)
      .bind(17, r.cpu_seconds);
  for (const auto& [i, t] : {std::pair{18, &r.started_at}, std::pair{19, &r.finished_at}}) {
    if (t->empty()) {
      ins.bind_null(i);
    } else {
      ins.bind(i, *t);
    }
  }
  ins.run();
  insert_each(db, insert_sql("iterations", "run_id, iteration, env_steps, mean_return, episodes"),
              r.run_id, r.iterations, bind_iteration);
  insert_each(db, insert_sql("episodes", "run_id, idx, iteration, length, return, truncated"),
              r.run_id, r.episodes, bind_episode);
  insert_each(db, insert_sql("diagnostics", "run_id, iteration, batch, mean_kl, max_kl, max_ratio"),
              r.run_id, r.diagnostics, bind_diagnostic);
}

}  // namespace

ImportSummary import_results(const std::string& dir_text, const std::string& store_path,
                             const ConfigValueCheck& check, const ConfigReader& reader) {
  const ResultsDir dir(dir_text);
  const std::map<std::string, ImportedStudy> studies = read_studies(dir, check);
  std::map<std::string, RunConfig> configs;  // config hash -> configuration
  std::map<std::string, ImportedRun> runs = read_runs(dir, configs, reader);
  const std::vector<Member> members = read_members(dir, studies, runs, configs);
  read_rows(dir, runs);
  std::vector<CellMember> cell_members;
  for (const Member& m : members) {
    cell_members.push_back(
        {m.study, m.cell, m.replicate, m.run_id, runs.at(m.run_id).numerics_version, m.source});
  }
  check_cell_members(cell_members, "import");

  // Everything parsed: check against the store, then write in one transaction.
  std::error_code ec;
  const bool existed = fs::exists(store_path, ec);
  if (existed) Store::validate_file(store_path);
  StoreLock lock(store_path);
  ImportSummary summary;
  try {
    Store store = Store::open_or_create(store_path);
    if (!existed) lock.lock_store_file();
    const Db& db = store_connection(store);
    Transaction tx(db);
    std::set<std::string> names;
    for (const auto& [name, s] : studies) {
      names.insert(name);
      Stmt st(db, "SELECT definition FROM studies WHERE name = ?");
      st.bind(1, name);
      if (st.step() && !same_study_runs(st.text(0), s.definition)) {
        throw InputError("import: study " + q(name) + " in '" + store_path +
                         "' has another definition than in '" + dir_text + "'");
      }
    }
    std::vector<CellMember> all = stored_cell_members(db, names, "store '" + store_path + "'");
    all.insert(all.end(), cell_members.begin(), cell_members.end());
    check_cell_members(all, "import");
    enum class Action { add, identical, replace };
    std::map<std::string, Action> action;
    for (const auto& [id, r] : runs) {
      Stmt s(db, "SELECT status FROM runs WHERE run_id = ?");
      s.bind(1, id);
      if (!s.step()) {
        action[id] = Action::add;
        continue;
      }
      const std::string status = s.text(0);
      if (!is_terminal(status)) {
        action[id] = Action::replace;
        continue;
      }
      const std::string difference = stored_run_difference(db, r);
      if (!difference.empty()) {
        throw InputError("import: run " + q(id) + " in '" + dir_text + "' conflicts with its " +
                         status + " copy in '" + store_path + "' (" + difference +
                         "); nothing was imported");
      }
      action[id] = Action::identical;
    }
    for (const auto& [name, s] : studies) {
      Stmt st(db, "SELECT 1 FROM studies WHERE name = ?");
      st.bind(1, name);
      if (st.step()) continue;
      Stmt ins(db, "INSERT INTO studies (name, definition, created_at) VALUES (?, ?, ?)");
      ins.bind_all(name, s.definition, utc_now()).run();
      ++summary.studies_added;
    }
    for (const auto& [id, r] : runs) {
      if (action[id] == Action::identical) {
        ++summary.runs_identical;
        continue;
      }
      if (action[id] == Action::replace) {
        for (const char* table : {"iterations", "diagnostics", "episodes", "runs"}) {
          Stmt d(db, std::string("DELETE FROM ") + table + " WHERE run_id = ?");
          d.bind(1, id).run();
        }
        ++summary.runs_replaced;
      } else {
        ++summary.runs_added;
      }
      insert_run(db, r);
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
