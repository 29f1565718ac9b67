// The `codelevel report` command run as a subprocess: --check on agreeing and disagreeing
// stores, incomplete studies, every output format, and clear errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "../report/fixtures.h"
#include "cli_run.h"
#include "common/rng.h"
#include "report/figures.h"

namespace codelevel::report {
namespace {

namespace fs = std::filesystem;
using ::codelevel::testing::run_split;
using testing::fill_synth;
using testing::SyntheticStore;

// A temp dir with synth.toml and a store filled by `fill`.
struct Fixture {
  std::string dir, study, store;
};

Fixture make_setup(const std::string& tag, const std::function<void(SyntheticStore&)>& fill) {
  Fixture s;
  s.dir = testing::temp_dir(tag);
  s.study = s.dir + "/synth.toml";
  s.store = s.dir + "/results.db";
  testing::write_text(s.study, testing::synth_study_toml());
  SyntheticStore store(s.store);
  fill(store);
  return s;
}

std::string args(const Fixture& s, const std::string& extra) {
  return "report --store '" + s.store + "' --study '" + s.study + "' " + extra;
}

TEST(ReportCli, CheckPassesWhenCellsAgreeWithThePaper) {
  Fixture s = make_setup("agree", [](SyntheticStore& st) {
    fill_synth(st, testing::paper_mean, nullptr, testing::synth_paper_budget_toml());
  });
  const auto r = run_split(args(s, "--check"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("check: OK, 8 cells consistent and adequately powered"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("8/8 cells consistent with the paper"), std::string::npos) << r.out;
}

TEST(ReportCli, CheckFailsAndNamesTheCellsThatDisagree) {
  Fixture s = make_setup("disagree", [](SyntheticStore& st) {
    fill_synth(
        st,
        [](const std::string& a, const std::string& e) {
          const double m = testing::paper_mean(a, e);
          if (a == "ppo" && e == "Hopper-v2") return 0.5 * m;     // far below
          if (a == "trpo" && e == "Walker2d-v2") return m + 200;  // disjoint CIs but within 15%
          return m;
        },
        nullptr, testing::synth_paper_budget_toml());
  });
  const auto r = run_split(args(s, "--check"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("check: REGRESSION, 1 of 8 cells inconsistent beyond the tolerance"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("ppo/Hopper-v2: REGRESSION: ours lower"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ours 1257 vs paper 2513, difference -1257"), std::string::npos) << r.err;
  // +200 is detected, but its whole CI lies within the 15% tolerance: consistent.
  EXPECT_NE(r.err.find("trpo/Walker2d-v2: consistent"), std::string::npos) << r.err;
  // The table still shows both disagreements as verdicts.
  EXPECT_NE(r.out.find("ours lower, -1257 (-50.0%)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ours higher, +200 (+7.2%)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6/8 cells consistent"), std::string::npos) << r.out;
}

TEST(ReportCli, IncompleteStudyListsMissingCellsInsteadOfFailing) {
  Fixture s = make_setup("missing", [](SyntheticStore& st) {
    fill_synth(st, testing::paper_mean, [](const std::string& a, const std::string& e) {
      return a == "trpo" && e == "Hopper-v2";
    });
    testing::SyntheticRun failed;
    failed.study = "synth";
    failed.cell = "trpo/Hopper-v2";
    failed.algo = "trpo";
    failed.env = "Hopper-v2";
    failed.status = "failed";
    failed.failure_reason = "NaN in policy loss";
    st.add_run(failed);
  });
  const auto r = run_split(args(s, ""));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("## Missing cells\n\n- trpo/Hopper-v2: no finished agent, 1 failed"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("NaN in policy loss"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ACLI > AAI on Hopper-v2: **not resolved** (missing cells)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("1 of 8 cells have no finished agents"), std::string::npos) << r.err;
  // As a regression check, a cell whose runs all failed is a regression.
  const auto c = run_split(args(s, "--check"));
  EXPECT_EQ(c.status, 1);
  EXPECT_NE(c.err.find("trpo/Hopper-v2: REGRESSION: no finished agent, 1 failed (NaN in policy "
                       "loss)"),
            std::string::npos)
      << c.err;
}

TEST(ReportCli, MissingStoreIsAClearError) {
  Fixture s = make_setup("nostore", [](SyntheticStore& st) { fill_synth(st); });
  const auto r = run_split("report --store '" + s.dir + "/nope.db' --study '" + s.study + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: store " + s.dir + "/nope.db not found"), std::string::npos) << r.err;
}

TEST(ReportCli, UnknownStudyIsAClearError) {
  Fixture s = make_setup("nostudy", [](SyntheticStore& st) { fill_synth(st); });
  const auto r = run_split("report --store '" + s.store + "' --study no-such-study");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: unknown study 'no-such-study'"), std::string::npos) << r.err;
}

TEST(ReportCli, BadReportDeclarationIsAOneLineErrorNamingTheStudy) {
  Fixture s = make_setup("badreport", [](SyntheticStore& st) { fill_synth(st); });
  std::string toml = testing::synth_study_toml();
  toml.replace(toml.find("\"trpo-plus-gt-trpo\""), 19, "\"trpo-wins\"");
  testing::write_text(s.study, toml);
  const auto r = run_split(args(s, ""));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: study " + s.study + ": [report] unknown claim 'trpo-wins' (known: "),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST(ReportCli, StudyWithoutRunsIsAClearError) {
  Fixture s = make_setup("noruns", [](SyntheticStore&) {});
  const auto r = run_split(args(s, ""));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("has no runs for study 'synth' (the store has no runs)"), std::string::npos)
      << r.err;
}

TEST(ReportCli, NonCodelevelStoreIsAClearError) {
  const std::string dir = testing::temp_dir("foreign");
  const std::string study = dir + "/synth.toml";
  testing::write_text(study, testing::synth_study_toml());
  { SyntheticStore st(dir + "/other.db", "something-else"); }
  testing::write_text(dir + "/text.db", "not sqlite at all, just text\n");
  auto r = run_split("report --store '" + dir + "/other.db' --study '" + study + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is not a codelevel store (meta.format = 'something-else'"),
            std::string::npos)
      << r.err;
  r = run_split("report --store '" + dir + "/text.db' --study '" + study + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is not a codelevel store"), std::string::npos) << r.err;
}

TEST(ReportCli, BadOptionsAreClearErrors) {
  Fixture s = make_setup("badopt", [](SyntheticStore& st) { fill_synth(st); });
  auto r = run_split(args(s, "--format pdf"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown --format 'pdf'"), std::string::npos) << r.err;
  r = run_split(args(s, "--score best"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("best"), std::string::npos) << r.err;
  r = run_split(args(s, "--ci bootstrap"));
  EXPECT_EQ(r.status, 2);
}

TEST(ReportCli, OutDirHoldsEveryFormatAndTheFigures) {
  Fixture s = make_setup("out", [](SyntheticStore& st) { fill_synth(st); });
  const std::string out = s.dir + "/report";
  const auto r = run_split(args(s, "--out '" + out + "'"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"report.md", "report.tex", "table.tex", "table.csv", "report.html",
                        "figures/learning_Hopper-v2.gp", "figures/learning_Hopper-v2.dat",
                        "figures/trust_region_Hopper-v2_train.gp",
                        "figures/trust_region_Walker2d-v2_heldout.dat"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  const std::string html = testing::read_text(out + "/report.html");
  EXPECT_NE(html.find("<table id=\"results\">"), std::string::npos);
  EXPECT_NE(html.find("REDUCED PROTOCOL"), std::string::npos);
  EXPECT_NE(html.find("step = &quot;trpo&quot;"), std::string::npos);  // configuration shown
  EXPECT_NE(html.find("test0001"), std::string::npos);                 // numerics version shown
  // The whole report as LaTeX: the same sections, tables scaled to the text width.
  const std::string tex = testing::read_text(out + "/report.tex");
  EXPECT_NE(tex.find("\\section*{Results}"), std::string::npos);
  EXPECT_NE(tex.find("\\resizebox{\\linewidth}{!}"), std::string::npos);
  EXPECT_NE(tex.find("\\section*{Configuration and numerics version of every cell}"),
            std::string::npos);
  if (gnuplot_available()) {
    EXPECT_TRUE(fs::exists(out + "/figures/learning_Hopper-v2.svg")) << r.err;
    EXPECT_TRUE(fs::exists(out + "/figures/trust_region_Hopper-v2_train.svg")) << r.err;
    EXPECT_NE(html.find("<svg"), std::string::npos);
    EXPECT_TRUE(fs::exists(out + "/figures/performance_profile.svg")) << r.err;
    EXPECT_NE(r.err.find("figures: 7/7 rendered by gnuplot"), std::string::npos) << r.err;
    EXPECT_NE(testing::read_text(out + "/report.md")
                  .find("![Performance profiles (rliable)]("
                        "figures/performance_profile.svg)"),
              std::string::npos);
  } else {
    EXPECT_NE(r.err.find("gnuplot not found"), std::string::npos) << r.err;
  }
}

TEST(ReportCli, ScoreFlagChangesTheScoreAndItsLabel) {
  Fixture s = make_setup("score", [](SyntheticStore& st) { fill_synth(st); });
  const auto r = run_split(args(s, "--score last100 --format csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  // last100 = target + mean(0..19) = target + 9.5 for every agent: a zero-width CI.
  EXPECT_NE(r.out.find("cell,synth,true,ppo/Hopper-v2,ppo,Hopper-v2,,last100,4,0,0,0,2522.5,"
                       "2522.5,2522.5,percentile,0.95,1000," +
                       std::to_string(derive_seed(0, "ppo/Hopper-v2")) + ","),
            std::string::npos)
      << r.out;
  const auto m = run_split(args(s, "--score max"));
  EXPECT_NE(m.out.find("score max (max over iterations"), std::string::npos) << m.out;
}

}  // namespace
}  // namespace codelevel::report
