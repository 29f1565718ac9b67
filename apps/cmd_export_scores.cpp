// `codelevel export-scores`: a study's per-agent scores as rliable reads them and its learning
// curves in long format (results/ecosystem_export.h).
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/error.h"
#include "harness/run_plan.h"
#include "results/csv_text.h"
#include "results/ecosystem_export.h"
#include "results/study.h"
#include "results/study_results.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_export_scores(const Args& args) {
  po::options_description desc(
      "codelevel export-scores --store S --study NAME [--score final5|max|last100|all] --out DIR\n"
      "Writes DIR/scores.json (score -> algorithm -> task -> per-agent scores, as rliable's\n"
      "score dicts are built from), DIR/scores.csv (the same, one row per agent and score) and\n"
      "DIR/curves.csv (run_id,algo,env,seed,iteration,env_step,episodic_return,episodes: each\n"
      "iteration's mean return, iterations without an episode left out). Other files in DIR\n"
      "are left alone. README, \"Scores for rliable\"");
  std::string store, study, score, out;
  desc.add_options()("help,h", "show this help")("store", po::value(&store)->required(),
                                                 "result store to read")(
      "study", po::value(&study)->required(), "study name or .toml path")(
      "score", po::value(&score), "final5, max, last100 or all (default: the study's score)")(
      "out", po::value(&out)->required(), "output directory (created if missing)");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  const results::StudyResults r =
      results::load_study_results(store, study, harness::check_config_value);
  std::vector<stats::Score> scores;
  if (score == "all") {
    scores = {stats::Score::final5, stats::Score::max, stats::Score::last100};
  } else {
    try {
      scores = {stats::parse_score(score.empty() ? r.study.score : score)};
    } catch (const InputError& e) {
      throw InputError("--score: " + std::string(e.what()) + " (or all)");
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    throw InputError("--out '" + out + "' is not a directory that can be created");
  }
  const std::vector<results::AgentScore> s = results::agent_scores(r, scores);
  const std::vector<results::CurvePoint> c = results::curve_points(r);
  results::write_text(out + "/scores.json", results::rliable_scores_json(s));
  results::write_text(out + "/scores.csv", results::scores_csv(s));
  results::write_text(out + "/curves.csv", results::curves_csv(c));
  std::printf("exported %zu agent score(s) and %zu curve point(s) of study %s to %s\n", s.size(),
              c.size(), r.study.name.c_str(), out.c_str());
  return 0;
}

}  // namespace codelevel::cli
