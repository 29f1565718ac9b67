// The one field table of IterationMetrics: every scalar column (metrics.csv, the store's
// `iterations` table) and every trust-region statistic (metrics.csv's train_* / heldout_*
// columns, the store's `diagnostics` table), in column order. The CSV header, the SQL column
// lists and binds and the finite-value check of the divergence rule are generated from it.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "algos/trainer.h"

namespace codelevel {

// A pointer to one scalar of IterationMetrics (its C++ type is its column type).
using IterationValue = std::variant<const int*, const std::int64_t*, const double*>;

// One scalar column of IterationMetrics.
struct IterationField {
  const char* name;                                    // CSV and SQL column name
  IterationValue (*value)(const IterationMetrics& m);  // the member it reads
  bool checked_finite;  // part of the divergence rule (timings are not)
};

#define CL_ITERATION_FIELD(member, checked)                                                 \
  IterationField {                                                                          \
#member, [](const IterationMetrics& m) -> IterationValue { return &m.member; }, checked \
  }

// Every scalar column, in CSV and schema order (results/schema.sql `iterations` after run_id).
inline const std::vector<IterationField>& iteration_fields() {
  static const std::vector<IterationField> table = {
      CL_ITERATION_FIELD(iteration, false),       CL_ITERATION_FIELD(env_steps, false),
      CL_ITERATION_FIELD(mean_return, true),      CL_ITERATION_FIELD(episodes, false),
      CL_ITERATION_FIELD(policy_loss, true),      CL_ITERATION_FIELD(value_loss, true),
      CL_ITERATION_FIELD(entropy, true),          CL_ITERATION_FIELD(mean_std, true),
      CL_ITERATION_FIELD(policy_lr, true),        CL_ITERATION_FIELD(value_lr, true),
      CL_ITERATION_FIELD(kl_bound, true),         CL_ITERATION_FIELD(trpo_accepted_step, false),
      CL_ITERATION_FIELD(seconds_rollout, false), CL_ITERATION_FIELD(seconds_gae, false),
      CL_ITERATION_FIELD(seconds_value, false),   CL_ITERATION_FIELD(seconds_policy, false),
  };
  return table;
}
#undef CL_ITERATION_FIELD

// One trust-region statistic of a diagnostics batch (all checked by the divergence rule).
struct DiagnosticsField {
  const char* name;                              // column name (CSV: prefixed by the batch)
  Real (*value)(const TrustRegionStats& stats);  // the member it reads
};

// A diagnostics batch of IterationMetrics: "train" or "heldout".
struct DiagnosticsBatch {
  const char* name;                                             // batch name
  const TrustRegionStats& (*stats)(const IterationMetrics& m);  // its statistics
};

// Every trust-region statistic, in CSV and schema order (results/schema.sql `diagnostics`).
inline const std::vector<DiagnosticsField>& diagnostics_fields() {
  static const std::vector<DiagnosticsField> table = {
      {"mean_kl", [](const TrustRegionStats& s) { return s.mean_kl; }},
      {"max_kl", [](const TrustRegionStats& s) { return s.max_kl; }},
      {"max_ratio", [](const TrustRegionStats& s) { return s.max_ratio; }},
  };
  return table;
}

// The diagnostics batches, in CSV and store order.
inline const std::vector<DiagnosticsBatch>& diagnostics_batches() {
  static const std::vector<DiagnosticsBatch> table = {
      {"train",
       [](const IterationMetrics& m) -> const TrustRegionStats& { return m.diagnostics.train; }},
      {"heldout",
       [](const IterationMetrics& m) -> const TrustRegionStats& { return m.diagnostics.heldout; }},
  };
  return table;
}

// The value of field `f` of `m` as a double (integers converted exactly).
inline double iteration_value(const IterationField& f, const IterationMetrics& m) {
  return std::visit([](auto* p) { return static_cast<double>(*p); }, f.value(m));
}

// The header of metrics.csv (no newline): the scalar columns, then <batch>_<statistic> for
// every diagnostics batch and statistic.
inline std::string iteration_csv_header() {
  std::string header;
  for (const auto& f : iteration_fields())
    header += (header.empty() ? "" : ",") + std::string(f.name);
  for (const auto& b : diagnostics_batches()) {
    for (const auto& f : diagnostics_fields()) header += "," + std::string(b.name) + "_" + f.name;
  }
  return header;
}

}  // namespace codelevel
