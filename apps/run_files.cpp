#include "apps/run_files.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <type_traits>
#include <variant>

#include "algos/iteration_fields.h"
#include "common/data_path.h"
#include "common/error.h"
#include "harness/checkpoint_seal.h"

namespace codelevel::cli {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

RunFiles::RunFiles(const std::string& dir, const TrainConfig& config, std::uint64_t seed,
                   bool resume)
    : dir_(dir), hash_(config_hash(config)), seed_(seed) {
  if (resume) {
    std::ifstream cfg(dir + "/config.toml");
    if (!cfg) throw InputError("--resume: '" + dir + "/config.toml' does not exist");
    std::string first;
    std::getline(cfg, first);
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
  std::ofstream cfg(dir + "/config.toml");
  if (!cfg) throw InputError("cannot write '" + dir + "/config.toml'");
  cfg << "# seed = " << seed << ", config hash " << hash_ << ", code " << code_version() << "\n"
      << to_toml(config);
  metrics_.open(dir + "/metrics.csv");
  metrics_ << iteration_csv_header() << '\n';
}

std::vector<double> RunFiles::resume_metrics(int iterations) {
  const std::string path = dir_ + "/metrics.csv";
  std::ifstream in(path);
  if (!in) throw InputError("--resume: '" + path + "' does not exist");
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
    returns.push_back(std::strtod(line.substr(start, end - start).c_str(), nullptr));
    rows.push_back(line);
  }
  if (static_cast<int>(rows.size()) < iterations) {
    throw InputError("--resume: '" + path + "' has " + std::to_string(rows.size()) +
                     " rows, the checkpoint is at iteration " + std::to_string(iterations));
  }
  in.close();
  {
    std::ofstream out(path + ".tmp");
    out << header << '\n';
    for (const auto& r : rows) out << r << '\n';
    if (!out) throw InputError("cannot write '" + path + ".tmp'");
  }
  std::filesystem::rename(path + ".tmp", path);
  metrics_.open(path, std::ios::app);
  return returns;
}

void RunFiles::write_checkpoint(const std::string& bytes) {
  const std::string path = dir_ + "/checkpoint.bin";
  {
    std::ofstream out(path + ".tmp", std::ios::binary | std::ios::trunc);
    const std::string sealed = harness::seal_checkpoint(bytes);
    out.write(sealed.data(), static_cast<std::streamsize>(sealed.size()));
    out.flush();
    if (!out) throw InputError("cannot write '" + path + ".tmp'");
  }
  std::filesystem::rename(path + ".tmp", path);
}

std::string RunFiles::read_checkpoint() const {
  const std::string path = dir_ + "/checkpoint.bin";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--resume: '" + path + "' does not exist");
  return harness::unseal_checkpoint(
      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
      "--resume: '" + path + "'");
}

void RunFiles::append_iteration(const IterationMetrics& m) {
  const char* sep = "";
  for (const auto& f : iteration_fields()) {
    metrics_ << sep;
    sep = ",";
    std::visit(
        [&](auto* p) {
          if constexpr (std::is_same_v<decltype(p), const double*>) {
            metrics_ << num(*p);
          } else {
            metrics_ << *p;
          }
        },
        f.value(m));
  }
  for (const auto& b : diagnostics_batches()) {
    for (const auto& f : diagnostics_fields()) {
      metrics_ << ',';
      if (m.has_diagnostics) metrics_ << num(f.value(b.stats(m)));
    }
  }
  metrics_ << '\n' << std::flush;
}

void RunFiles::write_episodes(const std::vector<EpisodeRecord>& episodes) {
  std::ofstream f(dir_ + "/episodes.csv");
  f << "iteration,length,return,truncated\n";
  for (const auto& e : episodes) {
    f << e.iteration << ',' << e.length << ',' << num(e.ret) << ',' << int(e.truncated) << '\n';
  }
}

void RunFiles::write_summary(double final5, double max_score, double seconds) {
  std::ofstream f(dir_ + "/summary.toml");
  f << "status = \"finished\"\nseed = " << seed_ << "\nconfig_hash = \"" << hash_
    << "\"\ncode_version = \"" << code_version() << "\"\nfinal5 = " << num(final5)
    << "\nmax = " << num(max_score) << "\nseconds = " << num(seconds) << "\n";
}

void RunFiles::write_failure(const std::string& reason) {
  std::ofstream f(dir_ + "/summary.toml");
  f << "status = \"failed\"\nseed = " << seed_ << "\nconfig_hash = \"" << hash_
    << "\"\ncode_version = \"" << code_version() << "\"\nreason = \"" << reason << "\"\n";
}

void RunFiles::iteration_done(const Trainer&, const IterationMetrics& m) { append_iteration(m); }

void RunFiles::checkpoint(const Trainer& trainer) {
  if (checkpointing_) write_checkpoint(trainer.checkpoint());
}

void RunFiles::finished(const Trainer& trainer) {
  checkpoint(trainer);
  write_episodes(trainer.episodes());
}

void RunFiles::failed(const Trainer&, const std::string& reason, int) { write_failure(reason); }

void RunFiles::interrupted(const Trainer&) {}

}  // namespace codelevel::cli
