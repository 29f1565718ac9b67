// The paper's published numbers as data: Tables 2 and 3 (means and 95% bootstrap CIs per
// algorithm x task, the printed AAI/ACLI rows, the "PPO (baselines)" row) and the appendix
// hyperparameter Tables 4-6, loaded from reference/paper/*.toml.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "stats/aai_acli.h"
#include "stats/power.h"

namespace codelevel::stats {

// One printed table cell: mean over agents of the per-agent score, and its 95% CI.
struct PaperCell {
  double mean = 0.0;            // episode-return units, as printed (rounded to an integer)
  std::optional<double> ci_lo;  // lower CI end, same units; absent if the paper prints none
  std::optional<double> ci_hi;  // upper CI end, same units; absent if the paper prints none
};

// A results table of the paper (Table 2 or Table 3).
struct PaperTable {
  std::string file;                     // path it was loaded from
  std::string source;                   // paper section / table label the numbers come from
  std::string agents;                   // agents per estimate, as stated (">= 80")
  std::optional<std::int64_t> steps;    // env steps per agent of the paper's protocol, if given
  int bootstrap_resamples = 0;          // bootstrap replicates per CI, as stated (1000)
  double confidence = 0.0;              // CI coverage (0.95)
  std::vector<std::string> envs;        // env ids in printed column order
  std::vector<std::string> algorithms;  // algorithm ids with a results row
  std::map<std::string, std::map<std::string, PaperCell>> results;  // [algorithm][env]
  std::map<std::string, std::map<std::string, double>> printed;     // [metric][env]: aai, acli
  std::map<std::string, double> baselines_ppo;  // [env] "PPO (baselines)" mean (Table 3 only)

  // The cell of `algorithm` on `env`; throws codelevel::InputError naming a missing one.
  const PaperCell& cell(std::string_view algorithm, std::string_view env) const;
  // The printed value of `metric` ("aai"/"acli") on `env`; throws InputError if absent.
  double printed_value(std::string_view metric, std::string_view env) const;
};

// The four ablation cells' printed means on `env` (needs ppo, ppo-m, trpo, trpo-plus rows).
CellMeans paper_cell_means(const PaperTable& table, std::string_view env);

// The agent count of `agents` text (">= 80" -> 80); 0 if it holds no number.
int stated_agents(const PaperTable& table);

// The arm of one published cell for a Welch comparison (stats/power.h): from its CI at the table's
// confidence and stated agent count (arm_from_published_ci), or, for a cell printed without a CI,
// its mean with no standard error (se2 0, df infinity).
ArmSummary paper_cell_arm(const PaperTable& table, const PaperCell& cell);

// Loads a results table. A missing or malformed file, or a missing / non-numeric field, throws
// codelevel::InputError naming the file and, where toml++ knows it, the line.
PaperTable load_paper_table(const std::string& path);

// Table 2 / Table 3 from their default place, data_path("reference/paper/table{2,3}.toml").
PaperTable load_paper_table2();
PaperTable load_paper_table3();

// One hyperparameter cell as printed: a number, a string ("N/A", "--", "returns", ...), or a
// list (hidden layer sizes, or a [lo, hi] clipping range).
using HyperValue = std::variant<double, std::string, std::vector<double>>;

// A hyperparameter row of the appendix tables.
struct HyperRow {
  std::string id;     // key in the TOML file, e.g. "policy_lr"
  std::string label;  // printed row label, e.g. "Policy LR (Adam)"
};

// The appendix hyperparameter tables (one per env).
struct PaperHyperparameters {
  std::string file;                               // path it was loaded from
  std::string source;                             // paper section / table labels
  std::vector<std::string> envs;                  // env ids, in paper table order (Tables 4, 5, 6)
  std::vector<std::string> algorithms;            // algorithm ids, in printed column order
  std::vector<HyperRow> rows;                     // row ids and printed labels, in printed order
  std::map<std::string, std::string> env_source;  // [env] table number, label and caption
  std::map<std::string, std::map<std::string, std::map<std::string, HyperValue>>>
      values;  // [env][algorithm][row id]

  // The printed value; throws codelevel::InputError naming a missing env/algorithm/row.
  const HyperValue& at(std::string_view env, std::string_view algorithm,
                       std::string_view row) const;
  // The value if it is a number, otherwise (e.g. "N/A") nothing; throws as at().
  std::optional<double> number(std::string_view env, std::string_view algorithm,
                               std::string_view row) const;
};

// Loads the hyperparameter tables; errors as load_paper_table. Every (env, algorithm) must
// give every row.
PaperHyperparameters load_paper_hyperparameters(const std::string& path);

// The hyperparameter tables from data_path("reference/paper/hyperparameters.toml").
PaperHyperparameters load_paper_hyperparameters();

}  // namespace codelevel::stats
