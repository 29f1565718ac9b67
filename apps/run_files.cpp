#include "apps/run_files.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <type_traits>
#include <variant>

#include "algos/iteration_fields.h"
#include "common/atomic_file.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/input_file.h"
#include "harness/checkpoint_seal.h"

namespace codelevel::cli {
namespace {

// The largest file of a run directory --resume reads (bytes): a Humanoid-v2 run at the full
// budget writes about 1 MiB of metrics and a checkpoint of a few MiB.
constexpr std::size_t kMaxResumedFileBytes = std::size_t{256} << 20;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// `text` as a TOML basic string: quoted, with quotes, backslashes and control characters escaped.
std::string toml_basic_string(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// A file of the run directory `train --resume` continues: the directory may be a stranger's, so
// each file is read as user input is, a regular file of at most kMaxResumedFileBytes.
std::string read_resumed_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError("--resume: '" + path + "' does not exist");
  }
  return read_input_file(path, "--resume:", kMaxResumedFileBytes);
}

}  // namespace

RunFiles::RunFiles(const std::string& dir, const TrainConfig& config, std::uint64_t seed,
                   bool resume)
    : dir_(dir), hash_(config_hash(config)), seed_(seed) {
  if (resume) {
    const std::string text = read_resumed_file(dir + "/config.toml");
    const std::string first = text.substr(0, text.find('\n'));
    const std::string expected = "# seed = " + std::to_string(seed) + ", config hash " + hash_;
    if (first.rfind(expected, 0) != 0) {
      throw InputError("--resume: '" + dir + "' holds a run of another configuration or seed (" +
                       first + ")");
    }
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output directory '" + dir + "': " + ec.message());
  write_file_atomically(dir + "/config.toml", "# seed = " + std::to_string(seed) +
                                                  ", config hash " + hash_ + ", code " +
                                                  code_version() + "\n" + to_toml(config));
  metrics_.open(dir + "/metrics.csv", true);
  metrics_.append(iteration_csv_header() + '\n');
}

std::vector<double> RunFiles::resume_metrics(int iterations) {
  const std::string path = dir_ + "/metrics.csv";
  std::istringstream in(read_resumed_file(path));
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> rows;
  std::vector<double> returns;
  std::size_t mean_return_column = 0;
  while (std::string(iteration_fields()[mean_return_column].name) != "mean_return") {
    ++mean_return_column;
  }
  while (static_cast<int>(rows.size()) < iterations && std::getline(in, line)) {
    std::size_t start = 0;
    for (std::size_t i = 0; i < mean_return_column && start != std::string::npos; ++i) {
      start = line.find(',', start);
      if (start != std::string::npos) ++start;
    }
    const std::size_t end = start == std::string::npos ? start : line.find(',', start);
    if (end == std::string::npos) {
      throw InputError("--resume: '" + path + "' has a malformed row");
    }
    double value = 0;
    const char* first = line.data() + start;
    const char* last = line.data() + end;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) {
      throw InputError("--resume: '" + path + "' row " + std::to_string(rows.size() + 1) +
                       ": mean_return '" + std::string(first, last) + "' is not a number");
    }
    returns.push_back(value);
    rows.push_back(line);
  }
  if (static_cast<int>(rows.size()) < iterations) {
    throw InputError("--resume: '" + path + "' has " + std::to_string(rows.size()) +
                     " rows, the checkpoint is at iteration " + std::to_string(iterations));
  }
  std::string kept = header + '\n';
  for (const auto& r : rows) kept += r + '\n';
  write_file_atomically(path, kept);
  metrics_.open(path, false);
  return returns;
}

void RunFiles::write_checkpoint(const std::string& bytes) {
  write_file_atomically(dir_ + "/checkpoint.bin", harness::seal_checkpoint(bytes));
}

std::string RunFiles::read_checkpoint() const {
  const std::string path = dir_ + "/checkpoint.bin";
  return harness::unseal_checkpoint(read_resumed_file(path), "--resume: '" + path + "'");
}

void RunFiles::append_iteration(const IterationMetrics& m) {
  std::ostringstream row;
  const char* sep = "";
  for (const auto& f : iteration_fields()) {
    row << sep;
    sep = ",";
    std::visit(
        [&](auto* p) {
          if constexpr (std::is_same_v<decltype(p), const double*>) {
            row << num(*p);
          } else {
            row << *p;
          }
        },
        f.value(m));
  }
  for (const auto& b : diagnostics_batches()) {
    for (const auto& f : diagnostics_fields()) {
      row << ',';
      if (m.has_diagnostics) row << num(f.value(b.stats(m)));
    }
  }
  row << '\n';
  metrics_.append(row.str());
}

void RunFiles::write_episodes(const std::vector<EpisodeRecord>& episodes) {
  std::string text = "iteration,length,return,truncated\n";
  for (const auto& e : episodes) {
    text += std::to_string(e.iteration) + ',' + std::to_string(e.length) + ',' + num(e.ret) + ',' +
            std::to_string(int(e.truncated)) + '\n';
  }
  write_file_atomically(dir_ + "/episodes.csv", text);
}

void RunFiles::write_summary(double final5, double max_score, double seconds) {
  write_file_atomically(dir_ + "/summary.toml",
                        "status = \"finished\"\nseed = " + std::to_string(seed_) +
                            "\nconfig_hash = \"" + hash_ + "\"\ncode_version = \"" +
                            code_version() + "\"\nfinal5 = " + num(final5) +
                            "\nmax = " + num(max_score) + "\nseconds = " + num(seconds) + "\n");
}

void RunFiles::write_failure(const std::string& reason) {
  write_file_atomically(dir_ + "/summary.toml",
                        "status = \"failed\"\nseed = " + std::to_string(seed_) +
                            "\nconfig_hash = \"" + hash_ + "\"\ncode_version = \"" +
                            code_version() + "\"\nreason = " + toml_basic_string(reason) + "\n");
}

void RunFiles::iteration_done(const Trainer&, const IterationMetrics& m) { append_iteration(m); }

void RunFiles::checkpoint(const Trainer& trainer) {
  if (checkpointing_) write_checkpoint(trainer.checkpoint());
}

void RunFiles::finished(const Trainer& trainer) {
  metrics_.close();
  checkpoint(trainer);
  write_episodes(trainer.episodes());
}

void RunFiles::failed(const Trainer&, const std::string& reason, int) {
  metrics_.close();
  write_failure(reason);
}

void RunFiles::interrupted(const Trainer&) {}

}  // namespace codelevel::cli
