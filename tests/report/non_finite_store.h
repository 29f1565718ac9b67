// The stores of the non-finite tests: the synthetic study with one cell replaced by four agents at
// the paper's mean, one or two of which hold a non-finite value, and the Markdown report of it.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fixtures.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

namespace codelevel::report::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A temp dir holding synth.toml and results.db.
struct StoreFiles {
  std::string dir, study, store;
};

// The synthetic study in a new temp dir: fill_synth without the cells `skip` names, then `extra`
// adds runs.
inline StoreFiles make_store(
    const std::string& tag, const std::function<bool(const std::string&, const std::string&)>& skip,
    const std::function<void(SyntheticStore&)>& extra) {
  StoreFiles s;
  s.dir = temp_dir(tag);
  s.study = s.dir + "/synth.toml";
  s.store = s.dir + "/results.db";
  write_text(s.study, synth_study_toml());
  SyntheticStore st(s.store);
  fill_synth(st, paper_mean, skip);
  extra(st);
  return s;
}

// Four agents at the paper's mean on (algo, env); agent `bad` has `value` at iteration 8 (and
// agent `bad2` has `value2`).
inline void cell_with_bad_agent(SyntheticStore& st, const std::string& algo, const std::string& env,
                                int bad, double value, int bad2 = -1, double value2 = 0.0) {
  const double m = paper_mean(algo, env);
  const double offsets[4] = {-60, -20, 20, 60};
  for (int r = 0; r < 4; ++r) {
    std::vector<double> curve(10, m + offsets[r]);
    if (r == bad) curve[8] = value;
    if (r == bad2) curve[8] = value2;
    add_agent(st, algo, env, r, curve);
  }
}

// The Markdown report of the store in `s`.
inline std::string markdown_of(const StoreFiles& s) {
  const StudyResults results = load_study_results(s.store, s.study);
  ReportOptions opt;
  opt.store_label = "results.db";
  opt.generator_version = "v";
  return render_markdown(build_report(results, opt));
}

}  // namespace codelevel::report::testing
