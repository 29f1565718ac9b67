// The store's start times reach the registered hypotheses' test (report/registered_hypotheses.h):
// results/study_results.h reads runs.started_at of every run of a cell, whatever its status;
// run_starts keeps the started runs; the report (report/study_report.h) passes them, so a family
// declared before every held-out agent's start is honoured, and one whose held-out agents the
// store shows started earlier, or does not show started, is not.
#include <sqlite3.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "report/registered_hypotheses.h"
#include "report/study_report.h"
#include "report/vocabulary.h"
#include "synthetic_store.h"

namespace codelevel::report {
namespace {

// The synthetic study at the paper's budget with two registered hypotheses: "first" on
// trpo/Walker2d-v2 (registered 10:00) and "second" on ppo/Hopper-v2 (registered 10:30, declaring
// family "own"), each held out on replicates 2-3.
std::string study_toml() {
  return testing::synth_paper_budget_toml() + R"(
[[report.hypothesis]]
id = "first"
statement = "TRPO scores above the paper on Walker2d-v2"
cells = ["trpo/Walker2d-v2"]
direction = "above"
score = "final5"
held_out_from = 2
held_out_agents = 2
registered = "2026-12-22, test"
registered_at = 2026-12-22T10:00:00Z

[[report.hypothesis]]
id = "second"
statement = "PPO scores below the paper on Hopper-v2"
cells = ["ppo/Hopper-v2"]
direction = "below"
score = "final5"
held_out_from = 2
held_out_agents = 2
registered = "2026-12-22, test"
registered_at = 2026-12-22T10:30:00Z
family = "own"
)";
}

// Runs `sql` on the store at `path`.
void exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) throw std::runtime_error("cannot open " + path);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  if (rc != SQLITE_OK) throw std::runtime_error(message);
}

// The synthetic study's store: every agent of fill_synth started at 11:00 (after both
// registrations); ppo/Hopper-v2 also has a failed replicate 4 started at 12:00 and a pending
// replicate 5 never started.
std::string store_of_study(const std::string& dir) {
  testing::write_text(dir + "/synth.toml", study_toml());
  const std::string path = dir + "/results.db";
  {
    testing::SyntheticStore st(path);
    testing::fill_synth(st, testing::paper_mean, nullptr, study_toml());
    for (const auto& [replicate, status] : {std::pair{4, "failed"}, std::pair{5, "pending"}}) {
      testing::SyntheticRun run;
      run.study = "synth";
      run.cell = "ppo/Hopper-v2";
      run.algo = "ppo";
      run.env = "Hopper-v2";
      run.replicate = replicate;
      run.status = status;
      if (run.status == "failed") run.failure_reason = "diverged";
      st.add_run(run);
    }
  }
  exec(path, "UPDATE runs SET started_at = '2026-12-22T11:00:00Z' WHERE status = 'finished'");
  exec(path, "UPDATE runs SET started_at = '2026-12-22T12:00:00Z' WHERE status = 'failed'");
  return path;
}

// The report of the study in `dir` as the store now holds it.
StudyReport report_of(const std::string& dir, StudyResults& results) {
  results = load_study_results(dir + "/results.db", dir + "/synth.toml");
  return build_report(results, ReportOptions{});
}

TEST(RegisteredHypothesesStore, EveryRunsStartIsReadWhateverItsStatus) {
  const std::string dir = testing::temp_dir("hypotheses-starts-read");
  store_of_study(dir);
  const StudyResults results = load_study_results(dir + "/results.db", dir + "/synth.toml");
  const CellResults* ppo = results.find("ppo", "Hopper-v2");
  ASSERT_NE(ppo, nullptr);
  ASSERT_EQ(ppo->starts.size(), 6u);
  for (int rep = 0; rep < 4; ++rep) {
    EXPECT_EQ(ppo->starts[rep].replicate, rep);
    EXPECT_EQ(ppo->starts[rep].status, "finished");
    EXPECT_EQ(ppo->starts[rep].started_at, "2026-12-22T11:00:00Z");
  }
  EXPECT_EQ(ppo->starts[4].status, "failed");
  EXPECT_EQ(ppo->starts[4].started_at, "2026-12-22T12:00:00Z");
  EXPECT_EQ(ppo->starts[5].status, "pending");
  EXPECT_EQ(ppo->starts[5].started_at, "");

  // The pending run was never started: it is no start. The others are, per cell and replicate.
  const std::vector<RunStart> starts = run_starts(results);
  EXPECT_EQ(starts.size(), 8u * 4u + 1u);
  int ppo_starts = 0;
  for (const RunStart& s : starts) {
    if (s.cell != "ppo/Hopper-v2") continue;
    ++ppo_starts;
    EXPECT_NE(s.replicate, 5);
    if (s.replicate == 4) {
      EXPECT_EQ(s.started_at, "2026-12-22T12:00:00Z");
    }
  }
  EXPECT_EQ(ppo_starts, 5);
}

TEST(RegisteredHypothesesStore, AFamilyDeclaredBeforeTheStoredStartsIsHonouredInTheReport) {
  const std::string dir = testing::temp_dir("hypotheses-starts-report");
  const std::string path = store_of_study(dir);
  StudyResults results;
  StudyReport r = report_of(dir, results);
  ASSERT_EQ(r.hypotheses.size(), 2u);
  EXPECT_EQ(r.hypotheses[0].family_name, "");
  EXPECT_EQ(r.hypotheses[1].family_name, "own");
  EXPECT_EQ(family_note_text(r.hypotheses[1].family_note), "");
  EXPECT_EQ(r.hypotheses[0].family, 1);
  EXPECT_EQ(r.hypotheses[1].family, 1);
  for (const HypothesisResult& h : r.hypotheses) {
    EXPECT_TRUE(h.combined.has_value()) << h.declaration.id << ": " << hypothesis_reason_text(h);
    EXPECT_NE(h.status, HypothesisStatus::not_testable) << hypothesis_reason_text(h);
  }

  // A held-out agent of the earlier hypothesis started before "second" was registered.
  exec(path,
       "UPDATE runs SET started_at = '2026-12-22T10:15:00Z' WHERE cell = 'trpo/Walker2d-v2' AND "
       "replicate = 2");
  r = report_of(dir, results);
  EXPECT_EQ(r.hypotheses[1].family_name, "");
  EXPECT_EQ(family_note_text(r.hypotheses[1].family_note),
            "Its family own is not honoured: registered at 2026-12-22T10:30:00Z, after held-out "
            "agent 2 of trpo/Walker2d-v2 started (2026-12-22T10:15:00Z); it is adjusted with the "
            "study's family.");
  EXPECT_EQ(r.hypotheses[0].family, 2);
  EXPECT_EQ(r.hypotheses[1].family, 2);

  // A finished held-out agent whose start the store does not record.
  exec(path,
       "UPDATE runs SET started_at = '2026-12-22T11:00:00Z' WHERE cell = 'trpo/Walker2d-v2'; "
       "UPDATE runs SET started_at = NULL WHERE cell = 'ppo/Hopper-v2' AND replicate = 3");
  r = report_of(dir, results);
  EXPECT_EQ(r.hypotheses[1].family_name, "");
  EXPECT_NE(family_note_text(r.hypotheses[1].family_note)
                .find("the store has no start time for 1 trained held-out "
                      "agent of it or of earlier hypotheses"),
            std::string::npos)
      << family_note_text(r.hypotheses[1].family_note);
  EXPECT_EQ(r.hypotheses[1].family, 2);
}

}  // namespace
}  // namespace codelevel::report
