// The one field table of IterationMetrics (algos/iteration_fields.h) matches the store schema's
// column lists (results/schema.sql, format codelevel-store-3) and the metrics.csv header that
// `codelevel train` always wrote, and drives the divergence rule's finite-value check.
#include "algos/iteration_fields.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/data_path.h"
#include "harness/divergence_check.h"

namespace codelevel {
namespace {

// The column names of `table` in results/schema.sql, in order (constraints skipped).
std::vector<std::string> schema_columns(const std::string& table) {
  std::ifstream in(data_path("results/schema.sql"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string sql = ss.str();
  const std::string open = "CREATE TABLE IF NOT EXISTS " + table + " (";
  const auto a = sql.find(open);
  EXPECT_NE(a, std::string::npos) << table;
  const auto b = sql.find("\n);", a);
  std::string body = sql.substr(a + open.size(), b - a - open.size());
  body = std::regex_replace(body, std::regex("--[^\n]*"), "");
  body = std::regex_replace(body, std::regex("CHECK \\([^)]*\\)"), "");
  body = std::regex_replace(body, std::regex("PRIMARY KEY \\([^)]*\\)"), "");
  std::vector<std::string> columns;
  std::stringstream items(body);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::smatch m;
    if (!std::regex_search(item, m, std::regex("^\\s*([a-z_]+)"))) continue;
    columns.push_back(m[1]);
  }
  return columns;
}

TEST(IterationFields, MatchTheSchemaColumns) {
  std::vector<std::string> iterations = {"run_id"};
  for (const auto& f : iteration_fields()) iterations.push_back(f.name);
  EXPECT_EQ(schema_columns("iterations"), iterations);
  std::vector<std::string> diagnostics = {"run_id", "iteration", "batch"};
  for (const auto& f : diagnostics_fields()) diagnostics.push_back(f.name);
  EXPECT_EQ(schema_columns("diagnostics"), diagnostics);
}

TEST(IterationFields, GenerateTheMetricsCsvHeader) {
  EXPECT_EQ(iteration_csv_header(),
            "iteration,env_steps,mean_return,episodes,policy_loss,value_loss,entropy,mean_std,"
            "policy_lr,value_lr,kl_bound,trpo_accepted_step,seconds_rollout,seconds_gae,"
            "seconds_value,seconds_policy,train_mean_kl,train_max_kl,train_max_ratio,"
            "heldout_mean_kl,heldout_max_kl,heldout_max_ratio");
}

TEST(IterationFields, EveryCheckedFieldIsPartOfTheDivergenceRule) {
  for (const auto& f : iteration_fields()) {
    IterationMetrics m;
    m.iteration = 2;
    std::visit(
        [](auto* p) {
          using T = std::remove_const_t<std::remove_pointer_t<decltype(p)>>;
          if constexpr (std::is_same_v<T, double>) {
            *const_cast<T*>(p) = std::numeric_limits<double>::quiet_NaN();
          }
        },
        f.value(m));
    const bool is_double = std::holds_alternative<const double*>(f.value(m));
    const std::string reason = harness::divergence_reason(m);
    if (f.checked_finite) {
      EXPECT_EQ(reason, "non-finite " + std::string(f.name) + " (nan) at iteration 2");
    } else if (is_double) {
      EXPECT_EQ(reason, "") << f.name << " (a timing) is not part of the rule";
    }
  }
  IterationMetrics m;
  m.has_diagnostics = true;
  m.diagnostics.heldout.max_ratio = std::numeric_limits<Real>::infinity();
  EXPECT_EQ(harness::divergence_reason(m),
            "non-finite diagnostics.heldout.max_ratio (inf) at iteration 0");
}

}  // namespace
}  // namespace codelevel
