// Import with the configuration layer's reading of each configuration (results/config_cell.h's
// ConfigReader: config_hash(parse_config_toml(text)) and every key's value): a configuration
// whose text hashes to its name but is not the canonical text of the configuration it sets is
// refused, a late key at its default decides the cell exactly, and every shipped configuration
// passes.
#include <gtest/gtest.h>

#include <filesystem>

#include "../harness/harness_test_util.h"
#include "algos/train_config.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/rng.h"
#include "harness/run_plan.h"
#include "results/config_cell.h"
#include "results/csv_text.h"
#include "results/results_export.h"
#include "results/results_import.h"
#include "results/run_update.h"
#include "results/store.h"

namespace fs = std::filesystem;

namespace codelevel::harness {

using namespace results;
namespace {

using testing::input_error_of;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

// The configuration layer's reading of a configuration text.
ConfigReading layer_reading(const std::string& text, const std::string& source) {
  const TrainConfig c = parse_config_toml(text, source);
  return {config_hash(c), to_toml(c) + late_keys_at_default(c)};
}

// Exports a store holding ppo #0 of a tiny study, finished after 3 iterations, to DIR/out.
std::string export_one_run(const TempDir& dir) {
  Store store = Store::open_or_create(dir / "r.db");
  Study study = parse_study(testing::tiny_study("c", 1, 768, "\"ppo\""), "c.toml");
  const auto plan = plan_study(study);
  store.register_study(study, run_identities(plan), run_identities(plan));
  store.start_run(plan[0].run_id, "h", true);
  RunUpdate u;
  u.run_id = plan[0].run_id;
  for (int i = 0; i < 3; ++i) {
    IterationMetrics m;
    m.iteration = i;
    m.mean_return = i;
    u.iterations.push_back(m);
  }
  u.status = "finished";
  u.iterations_done = 3;
  store.update_run(u);
  export_results(dir / "r.db", {"c"}, dir / "out");
  return plan[0].run_id;
}

TEST(ConfigHashImport, NonCanonicalConfigurationTextIsRefusedByTheLayersReading) {
  TempDir dir;
  const std::string id = export_one_run(dir);
  const std::string hash = id.substr(0, 16);
  const std::string version = id.substr(id.rfind('-') + 1);
  // The same configuration with a comment: another text, so another FNV-1a name, seed and id.
  const std::string text = read_file(dir / ("out/configs/" + hash + ".toml")) + "# note\n";
  char forged[20];
  std::snprintf(forged, sizeof forged, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  write_file(dir / ("out/configs/" + std::string(forged) + ".toml"), text);
  const std::uint64_t seed = agent_seed(forged, 0);
  const std::string new_id = make_run_id(forged, seed, version);
  const std::uint64_t old_seed = std::stoull(id.substr(17, id.rfind('-') - 17));
  for (const char* name : {"runs.csv", "study_runs.csv", "timing.csv"}) {
    std::string t = read_file(dir / ("out/" + std::string(name)));
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{id, new_id},
          {"," + std::to_string(old_seed) + ",", "," + std::to_string(seed) + ","},
          {"," + hash + ",", "," + std::string(forged) + ","}}) {
      for (auto at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size())) {
        t.replace(at, from.size(), to);
      }
    }
    write_file(dir / ("out/" + std::string(name)), t);
  }
  for (const char* name : {"iterations.csv.gz", "episodes.csv.gz", "diagnostics.csv.gz"}) {
    std::string t = read_maybe_gzip(dir / ("out/" + std::string(name)));
    for (auto at = t.find(id); at != std::string::npos; at = t.find(id, at + new_id.size())) {
      t.replace(at, id.size(), new_id);
    }
    write_gzip(dir / ("out/" + std::string(name)), t);
  }
  // The results layer alone cannot tell; the configuration layer can.
  EXPECT_EQ(input_error_of([&] { import_results(dir / "out", dir / "a.db"); }), "");
  const std::string e =
      input_error_of([&] { import_results(dir / "out", dir / "b.db", {}, layer_reading); });
  EXPECT_NE(e.find(std::string(forged) + ".toml: the configuration it sets hashes to " + hash),
            std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(dir / "b.db"));
}

TEST(ConfigHashImport, ALateKeyAtItsDefaultDecidesTheCellExactly) {
  const std::string text = to_toml(resolve_config("trpo", "Walker2d-v2", {}));
  ASSERT_EQ(text.find("sigma_as_variance"), std::string::npos);  // omitted at its default
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  Study s = parse_study(
      "name = \"g\"\ndescription = \"d\"\nagents = 1\nsteps = 999424\nenvs = [\"Walker2d-v2\"]\n"
      "algos = [\"trpo\"]\n[[grid]]\nkey = \"sigma_as_variance\"\nvalues = [false, true]\n",
      "g.toml");
  const Cell on{"trpo", "Walker2d-v2", {{"sigma_as_variance", "true"}}};
  const Cell off{"trpo", "Walker2d-v2", {{"sigma_as_variance", "false"}}};
  // Alone, the results layer cannot tell which value the omitted key holds.
  const RunConfig guessed = check_run_config(text, hash, "c.toml");
  EXPECT_EQ(StudyCellFit(s, {&guessed}).mismatch(guessed, on), "");
  // The configuration layer's values can.
  const RunConfig read = check_run_config(text, hash, "c.toml", layer_reading);
  const StudyCellFit fit(s, {&read});
  EXPECT_EQ(fit.mismatch(read, off), "");
  EXPECT_NE(fit.mismatch(read, on).find("has sigma_as_variance = 'false', the cell 'true'"),
            std::string::npos)
      << fit.mismatch(read, on);
}

TEST(ConfigHashImport, ShippedConfigurationsPassTheLayersReading) {
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(data_path("reference/results"))) {
    if (e.path().parent_path().filename() != "configs" || e.path().extension() != ".toml") {
      continue;
    }
    const std::string path = e.path().string();
    EXPECT_EQ(input_error_of([&] {
                check_run_config(read_file(path), e.path().stem().string(), path, layer_reading);
              }),
              "")
        << path;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace codelevel::harness
