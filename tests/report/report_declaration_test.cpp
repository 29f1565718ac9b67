// The [report] section of a study: the declared claims, aggregates and figures, the documented
// default without one, and a one-line InputError naming the study file for every bad entry.
#include <gtest/gtest.h>

#include "common/error.h"
#include "report/report_declaration.h"
#include "report/stored_results.h"

namespace codelevel::report {
namespace {

const char* kBase = R"(name = "d"
agents = 2
steps = 4096
envs = ["Walker2d-v2"]
algos = ["ppo", "ppo-m", "trpo", "trpo-plus"]
[[grid]]
key = "lr_annealing"
values = [true, false]
[[grid]]
key = "policy_lr"
values = [1e-5, 1e-4, 2e-4]
)";

ReportDeclaration declare(const std::string& report) {
  return report_declaration(results::parse_study(kBase + report, "d.toml"));
}

// The message of the InputError `report` raises ("" if none).
std::string error_of(const std::string& report) {
  try {
    declare(report);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReportDeclaration, ReadsClaimsAggregatesAndFigures) {
  const ReportDeclaration d = declare(R"([report]
claims = ["trpo-plus-gt-trpo", "acli-gt-aai"]
aggregates = ["acli", "aai"]
standing = { "Walker2d-v2" = 1 }
[[report.figure]]
kind = "ablation"
lr_axis = "policy_lr"
toggles = ["lr_annealing"]
[[report.figure]]
kind = "learning_curves"
)");
  EXPECT_TRUE(d.declared);
  ASSERT_EQ(d.claims.size(), 2u);
  EXPECT_EQ(d.claims[0]->text, "TRPO+ > TRPO");
  EXPECT_EQ(d.claims[1]->computation, ClaimComputation::acli_above_aai);
  EXPECT_EQ(d.aggregates, (std::vector<std::string>{"acli", "aai"}));
  EXPECT_FALSE(d.has_aggregate("rliable"));
  EXPECT_EQ(d.standing, (std::map<std::string, double>{{"Walker2d-v2", 1.0}}));
  ASSERT_EQ(d.figures.size(), 2u);
  EXPECT_EQ(d.figures[0].kind, FigureKind::ablation);
  EXPECT_EQ(d.figures[0].lr_axis, "policy_lr");
  EXPECT_EQ(d.figures[0].toggles, (std::vector<std::string>{"lr_annealing"}));
  EXPECT_EQ(d.figures[1].kind, FigureKind::learning_curves);
}

TEST(ReportDeclaration, StudyWithoutReportGetsTheDefault) {
  const ReportDeclaration d = declare("");
  EXPECT_FALSE(d.declared);
  EXPECT_TRUE(d.claims.empty());
  EXPECT_EQ(d.aggregates, (std::vector<std::string>{"rliable"}));
  EXPECT_FALSE(d.attribution);
  ASSERT_EQ(d.figures.size(), 3u);
  EXPECT_EQ(d.figures[2].kind, FigureKind::trust_region);
}

TEST(ReportDeclaration, SurvivesTheStoredDefinition) {
  const Study s = results::parse_study(
      std::string(kBase) + "[report]\nclaims = [\"trpo-plus-gt-trpo\"]\n", "d.toml");
  const Study back = results::parse_study(results::study_to_toml(s), "stored");
  ASSERT_TRUE(back.report_toml);
  EXPECT_EQ(*back.report_toml, *s.report_toml);
  EXPECT_EQ(report_declaration(back).claims.at(0)->id, "trpo-plus-gt-trpo");
}

TEST(ReportDeclaration, BadEntriesAreOneLineErrorsNamingTheStudy) {
  const std::pair<const char*, const char*> cases[] = {
      {"[report]\nclaims = [\"ppo-wins\"]\n", "unknown claim 'ppo-wins'"},
      {"[report]\naggregates = [\"median\"]\n", "unknown aggregate 'median'"},
      {"[report]\ncolour = true\n", "unknown key 'colour'"},
      {"[report]\n[[report.figure]]\nkind = \"pie\"\n", "unknown figure kind 'pie'"},
      {"[report]\n[[report.figure]]\nkind = \"ablation\"\ntoggles = [\"lr_annealing\"]\n",
       "without 'lr_axis'"},
      {"[report]\n[[report.figure]]\nkind = \"ablation\"\nlr_axis = \"value_lr\"\n"
       "toggles = [\"lr_annealing\"]\n",
       "lr_axis 'value_lr' is not a grid key"},
      {"[report]\n[[report.figure]]\nkind = \"ablation\"\nlr_axis = \"policy_lr\"\n"
       "toggles = [\"value_clipping\"]\n",
       "toggle 'value_clipping' is not a grid key"},
      {"[report]\n[[report.figure]]\nkind = \"ablation\"\nlr_axis = \"lr_annealing\"\n"
       "toggles = [\"policy_lr\"]\n",
       "toggle 'policy_lr' has 3 values, not 2"},
      {"[report]\nclaims = [\"acli-gt-aai\"]\n", "claim 'acli-gt-aai' needs aggregate 'aai'"},
      {"[report]\nclaims = [\"ppo-noclip-ge-ppo-m\"]\n", "needs algorithm 'ppo-noclip'"},
      {"[report]\nattribution = true\n", "needs a [design]"},
      {"[report]\nstanding = { \"Hopper-v2\" = 1.5 }\n",
       "standing: env 'Hopper-v2' is not a task of the study"},
      {"[report]\nstanding = { \"Walker2d-v2\" = -1 }\n",
       "'Walker2d-v2' must be a positive number"},
      {"[report]\nstanding = { \"Walker2d-v2\" = \"slow\" }\n", "must be a positive number"},
      {"[report]\nstanding = 1.5\n", "'standing' must be a table"},
      {"[report]\n[[report.figure]]\nkind = \"learning_curves\"\nlr_axis = \"policy_lr\"\n",
       "unknown key 'lr_axis'"},
  };
  for (const auto& [report, want] : cases) {
    const std::string e = error_of(report);
    EXPECT_NE(e.find("study d.toml: [report] "), std::string::npos) << report << " -> " << e;
    EXPECT_NE(e.find(want), std::string::npos) << report << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// Other implementations' published numbers: sources of the suite's file that report a cell of
// a study without grid values.
TEST(ReportDeclaration, PublishedSourcesAreKnownAndReportACellOfTheStudy) {
  const std::string base = R"(name = "p"
agents = 2
steps = 4096
envs = ["Walker2d-v2"]
algos = ["ppo-m", "trpo"]
)";
  const auto parse = [&](const std::string& toml) {
    return report_declaration(results::parse_study(toml, "p.toml"));
  };
  const ReportDeclaration d = parse(base + "[report]\npublished = [\"tianshou-ppo-trpo-v3\"]\n");
  ASSERT_EQ(d.published.size(), 1u);
  EXPECT_EQ(d.published[0].id, "tianshou-ppo-trpo-v3");
  EXPECT_EQ(d.published[0].score, stats::Score::max);

  const auto error = [&](const std::string& toml) -> std::string {
    try {
      parse(toml);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::pair<std::string, std::string> cases[] = {
      {base + "[report]\npublished = [\"sb3\"]\n",
       "study p.toml: [report] published: unknown source 'sb3' (known: "
       "openrlbenchmark-cleanrl-ppo, openrlbenchmark-baselines-ppo2, cleanrl-ppo-v4, "
       "tianshou-ppo-trpo-v3)"},
      {base + "[report]\npublished = [\"tianshou-ppo-trpo-v3\", \"tianshou-ppo-trpo-v3\"]\n",
       "source 'tianshou-ppo-trpo-v3' named twice"},
      {base + "[report]\npublished = [\"cleanrl-ppo-v4\"]\n",
       "published: source 'cleanrl-ppo-v4' reports no cell of the study"},
      {base + "[report]\npublished = []\n", "'published' is empty"},
      {base + "[report]\npublished = \"cleanrl-ppo-v4\"\n", "must be an array of strings"},
      {std::string(kBase) + "[report]\npublished = [\"cleanrl-ppo-v4\"]\n",
       "study p.toml: [report] 'published' compares cells of a preset on a task; this study's "
       "cells have grid values"},
  };
  for (const auto& [toml, want] : cases) {
    const std::string e = error(toml);
    EXPECT_NE(e.find(want), std::string::npos) << toml << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(ReportDeclaration, EveryShippedStudyDeclaresAValidReport) {
  for (const char* name : {"table2", "table3", "ablation", "quick", "trust-region", "attribution",
                           "attribution-quick"}) {
    const Study s = results::load_study(name);
    EXPECT_TRUE(report_declaration(s).declared) << name;
  }
  const ReportDeclaration abl = report_declaration(results::load_study("ablation"));
  ASSERT_EQ(abl.figures.size(), 1u);
  EXPECT_EQ(abl.figures[0].lr_axis, "policy_lr");
  EXPECT_EQ(abl.figures[0].toggles, (std::vector<std::string>{"value_clipping", "reward_scaling",
                                                              "initialization", "lr_annealing"}));
}

TEST(ReportDeclaration, ReadsTheCellAStudyExplains) {
  const ReportDeclaration d = declare(
      "[report]\nexplains = { study = \"table2\", cell = \"trpo/Walker2d-v2\", candidate = "
      "\"the terminal push\" }\n");
  ASSERT_TRUE(d.explains);
  EXPECT_EQ(d.explains->study, "table2");
  EXPECT_EQ(d.explains->cell, "trpo/Walker2d-v2");
  EXPECT_EQ(d.explains->candidate, "the terminal push");
  EXPECT_FALSE(declare("[report]\naggregates = [\"scores\"]\n").explains);
}

TEST(ReportDeclaration, BadExplainsIsAOneLineErrorNamingTheFileAndKey) {
  const auto bad = [](const std::string& entry) {
    return error_of("[report]\nexplains = " + entry + "\n");
  };
  const std::string ok = R"(study = "table2", cell = "trpo/Walker2d-v2", candidate = "c")";
  EXPECT_EQ(bad("\"table2\""),
            "study d.toml: [report] explains: must be a table { study = ..., cell = ..., "
            "candidate = ... }");
  EXPECT_EQ(bad("{ " + ok + ", why = \"x\" }"),
            "study d.toml: [report] explains: unknown key 'why' (known: study, cell, candidate)");
  EXPECT_EQ(bad(R"({ study = "table2", cell = "trpo/Walker2d-v2" })"),
            "study d.toml: [report] explains: missing 'candidate'");
  EXPECT_EQ(bad(R"({ cell = "trpo/Walker2d-v2", candidate = "c" })"),
            "study d.toml: [report] explains: missing 'study'");
  EXPECT_EQ(bad(R"({ study = "table2", cell = 3, candidate = "c" })"),
            "study d.toml: [report] explains: 'cell' must be a non-empty string");
  EXPECT_EQ(bad(R"({ study = "table2", cell = "trpo", candidate = "c" })"),
            "study d.toml: [report] explains: cell 'trpo' is not '<algo>/<env>' (a cell of the "
            "paper table)");
  EXPECT_EQ(bad(R"({ study = "table2", cell = "trpo/Walker2d-v2/lr=1", candidate = "c" })"),
            "study d.toml: [report] explains: cell 'trpo/Walker2d-v2/lr=1' is not '<algo>/<env>' "
            "(a cell of the paper table)");
  EXPECT_EQ(bad(R"({ study = "d", cell = "trpo/Walker2d-v2", candidate = "c" })"),
            "study d.toml: [report] explains: study 'd' is this study");
}

// Two levels of a two-valued grid axis compared cell by cell (report/grid_contrast.h).
TEST(ReportDeclaration, ContrastNamesATwoValuedGridKeyAndOneOfItsValues) {
  const ReportDeclaration d =
      declare("[report]\ncontrast = { key = \"lr_annealing\", baseline = true }\n");
  ASSERT_TRUE(d.contrast.has_value());
  EXPECT_EQ(d.contrast->first, "lr_annealing");
  EXPECT_EQ(d.contrast->second, "true");
  EXPECT_FALSE(declare("[report]\naggregates = []\n").contrast.has_value());
  const std::pair<std::string, std::string> cases[] = {
      {"[report]\ncontrast = { key = \"policy_lr\", baseline = \"1e-05\" }\n",
       "contrast: grid key 'policy_lr' has 3 values (a contrast needs exactly 2)"},
      {"[report]\ncontrast = { key = \"clip_eps\", baseline = true }\n",
       "contrast: key 'clip_eps' is not a grid key"},
      {"[report]\ncontrast = { key = \"lr_annealing\", baseline = \"yes\" }\n",
       "contrast: baseline 'yes' is not a value of grid key 'lr_annealing'"},
      {"[report]\ncontrast = { key = \"lr_annealing\" }\n",
       "contrast needs both 'key' and 'baseline'"},
      {"[report]\ncontrast = { key = \"lr_annealing\", base = true }\n",
       "contrast: unknown or malformed entry 'base' (known: key, baseline)"},
      {"[report]\ncontrast = \"lr_annealing\"\n", "'contrast' must be a table"},
  };
  for (const auto& [report, want] : cases) {
    const std::string e = error_of(report);
    EXPECT_NE(e.find("study d.toml: [report] "), std::string::npos) << report << " -> " << e;
    EXPECT_NE(e.find(want), std::string::npos) << report << " -> " << e;
  }
}

}  // namespace
}  // namespace codelevel::report
