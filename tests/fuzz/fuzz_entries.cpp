#include "tests/fuzz/fuzz_entries.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "algos/train_config.h"
#include "common/error.h"
#include "envs/action_sequence.h"
#include "harness/run_plan.h"
#include "report/report_declaration.h"
#include "results/csv_text.h"
#include "results/foreign_runs.h"
#include "results/results_import.h"
#include "results/study.h"
#include "stats/paper_reference.h"
#include "stats/published_numbers.h"

namespace fs = std::filesystem;

namespace codelevel::fuzz {
namespace {

// A broken invariant (not a rejected input): a finding, reported as an uncaught exception.
[[noreturn]] void broken(const std::string& what) { throw std::logic_error("fuzz: " + what); }

// This process's scratch directory, removed at exit.
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("codelevel-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// The scratch directory, created on first use.
const fs::path& scratch() {
  static const Scratch s;
  return s.dir;
}

// Writes `size` bytes at `data` to `path`, creating its directory.
void write_bytes(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  fs::create_directories(path.parent_path());
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Whether two doubles are the same value (NaNs alike, the sign of zero kept).
bool same_number(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

// A field's numbers must survive exact_number / to_string and back.
void check_numbers(const std::string& field) {
  double v = 0;
  if (results::parse_exact_number(field, v)) {
    double back = 0;
    if (!results::parse_exact_number(results::exact_number(v), back) || !same_number(v, back)) {
      broken("exact_number does not read back '" + field + "'");
    }
  }
  std::int64_t n = 0;
  if (results::parse_integer(field, n)) {
    std::int64_t back = 0;
    if (!results::parse_integer(std::to_string(n), back) || back != n) {
      broken("integer does not read back '" + field + "'");
    }
  }
}

// Whether a table written by csv_record reads back as itself: every table but those of one column
// whose record is empty (written as a blank line, which the reader skips) and those whose first
// header field starts with a byte-order mark (which the reader strips).
bool writable(const results::CsvTable& t) {
  if (!t.header.empty() && t.header[0].rfind("\xEF\xBB\xBF", 0) == 0) return false;
  if (t.header.size() != 1) return true;
  if (t.header[0].empty()) return false;
  return std::none_of(t.records.begin(), t.records.end(),
                      [](const std::vector<std::string>& r) { return r[0].empty(); });
}

// The text between "== <name>" lines, by name; text before the first such line is ignored.
std::vector<std::pair<std::string, std::string>> split_files(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> files;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t eol = text.find('\n', i);
    if (eol == std::string::npos) eol = text.size();
    const std::string line = text.substr(i, eol - i);
    if (line.rfind("== ", 0) == 0) {
      files.emplace_back(line.substr(3), "");
    } else if (!files.empty()) {
      files.back().second += text.substr(i, std::min(eol + 1, text.size()) - i);
    }
    i = eol + 1;
  }
  return files;
}

// Whether `name` is a file a results directory may hold: a table, or studies/ or configs/ and a
// plain file name (no directory, no dot file), each optionally gzip-compressed.
bool results_file_name(const std::string& name) {
  static const std::vector<std::string> tables = {"runs.csv",        "study_runs.csv",
                                                  "iterations.csv",  "episodes.csv",
                                                  "diagnostics.csv", "timing.csv"};
  for (const std::string& t : tables) {
    if (name == t || name == t + ".gz") return true;
  }
  for (const std::string dir : {"studies/", "configs/"}) {
    if (name.rfind(dir, 0) != 0) continue;
    const std::string file = name.substr(dir.size());
    return !file.empty() && file[0] != '.' && file.find_first_of("/\\") == std::string::npos &&
           file.find('\0') == std::string::npos && file.size() < 200;
  }
  return false;
}

}  // namespace

int fuzz_one_csv_text(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b) {
    const fs::path file = scratch() / "table.csv.gz";
    write_bytes(file, data, size);
    text = results::read_maybe_gzip(file.string());
  }
  const results::CsvTable t = results::parse_csv(text, "fuzz.csv");
  if (t.records.size() != t.lines.size()) broken("records and lines differ in number");
  for (const std::string& f : t.header) check_numbers(f);
  std::string written = results::csv_record(t.header);
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    if (t.records[i].size() != t.header.size()) broken("a record's width is not the header's");
    if (i > 0 && t.lines[i] <= t.lines[i - 1]) broken("record lines do not increase");
    for (const std::string& f : t.records[i]) check_numbers(f);
    written += results::csv_record(t.records[i]);
  }
  if (!writable(t)) return 0;
  const results::CsvTable back = results::parse_csv(written, "written.csv");
  if (back.header != t.header || back.records != t.records) {
    broken("a table does not read back as written");
  }
  return 0;
}

int fuzz_one_study(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const results::Study s = results::parse_study(text, "fuzz.toml", harness::check_config_value);
  const std::string canonical = results::study_to_toml(s);
  results::Study back;
  try {
    back = results::parse_study(canonical, "canonical.toml", harness::check_config_value);
  } catch (const InputError& e) {
    broken(std::string("the canonical form does not parse: ") + e.what());
  }
  if (results::study_to_toml(back) != canonical) broken("the canonical form is not a fixed point");
  if (!results::same_study_runs(canonical, results::study_to_toml(back))) {
    broken("a study does not define the runs of its canonical form");
  }
  report::report_declaration(s);
  return 0;
}

int fuzz_one_results_import(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = scratch() / "results";
  const fs::path store = scratch() / "store.db";
  fs::remove_all(dir);
  for (const char* suffix : {"", "-journal", "-wal", "-shm", ".lock"}) {
    fs::remove(store.string() + suffix);
  }
  fs::create_directories(dir / "studies");
  for (const auto& [name, content] :
       split_files(std::string(reinterpret_cast<const char*>(data), size))) {
    if (!results_file_name(name)) continue;
    write_bytes(dir / name, reinterpret_cast<const std::uint8_t*>(content.data()), content.size());
  }
  results::import_results(dir.string(), store.string(), harness::check_config_value);
  return 0;
}

int fuzz_one_foreign_runs(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fs::path file = scratch() / "episodes.csv";
  write_bytes(file, data + 1, size - 1);
  results::ForeignConversion c;
  c.format = data[0] % 2 == 0 ? results::ForeignFormat::monitor : results::ForeignFormat::cleanrl;
  c.files = {file.string()};
  c.study = "fuzz";
  c.algo = "ppo";
  c.env = "Hopper-v2";
  c.implementation = "fuzz";
  c.steps = 100000;
  c.out_dir = (scratch() / "converted").string();
  const results::ForeignSummary s = results::convert_foreign_runs(c);
  if (s.runs != 1 || s.iterations != 49) broken("a conversion of one file has the wrong shape");
  return 0;
}

int fuzz_one_actions(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fs::path file = scratch() / "actions.csv";
  write_bytes(file, data + 1, size - 1);
  const std::vector<double> high(1 + data[0] % 17, 1.0);
  const ActionSequence seq = ActionSequence::parse(file.string(), high);
  for (int t = 0;; ++t) {
    const auto a = seq.at(t);
    if (!a) break;
    if (a->size() != high.size()) broken("an action row has the wrong width");
    for (double v : *a) {
      if (!std::isfinite(v)) broken("a non-finite action was accepted");
    }
  }
  return 0;
}

int fuzz_one_data_file(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fs::path file = scratch() / "data.toml";
  write_bytes(file, data + 1, size - 1);
  switch (data[0] % 3) {
    case 0: {
      const stats::PaperTable t = stats::load_paper_table(file.string());
      stats::stated_agents(t);
      for (const auto& [algo, cells] : t.results) {
        for (const auto& [env, cell] : cells) stats::paper_cell_arm(t, cell);
      }
      break;
    }
    case 1: {
      const stats::PaperHyperparameters h = stats::load_paper_hyperparameters(file.string());
      for (const std::string& env : h.envs) {
        for (const std::string& algo : h.algorithms) {
          for (const stats::HyperRow& row : h.rows) h.number(env, algo, row.id);
        }
      }
      break;
    }
    default:
      stats::load_published_sources(file.string());
  }
  return 0;
}

int fuzz_one_train_config(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find("\n--\n");
  TrainConfig c;
  if (split == std::string::npos) {
    c = parse_config_toml(text, "fuzz.toml");
  } else {
    static const TrainConfig preset = resolve_config("ppo", "Hopper-v2", {});
    c = preset;
    std::size_t i = split + 4;
    while (i < text.size()) {
      std::size_t eol = text.find('\n', i);
      if (eol == std::string::npos) eol = text.size();
      apply_override(c, text.substr(i, eol - i));
      i = eol + 1;
    }
    c.validate();
  }
  const std::string canonical = to_toml(c);
  TrainConfig back;
  try {
    back = parse_config_toml(canonical, "canonical.toml");
  } catch (const InputError& e) {
    broken(std::string("the canonical form does not parse: ") + e.what());
  }
  if (to_toml(back) != canonical || config_hash(back) != config_hash(c)) {
    broken("a configuration does not read back as written");
  }
  return 0;
}

const std::vector<NamedEntry>& fuzz_entries() {
  static const std::vector<NamedEntry> entries = {
      {"csv_text", fuzz_one_csv_text},
      {"study", fuzz_one_study},
      {"results_import", fuzz_one_results_import},
      {"foreign_runs", fuzz_one_foreign_runs},
      {"actions", fuzz_one_actions},
      {"data_file", fuzz_one_data_file},
      {"train_config", fuzz_one_train_config},
  };
  return entries;
}

}  // namespace codelevel::fuzz
