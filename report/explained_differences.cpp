#include "report/explained_differences.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "common/data_path.h"
#include "common/error.h"
#include "report/run_config.h"
#include "report/text_format.h"
#include "report/vocabulary.h"
#include "results/registered_studies.h"
#include "stats/power.h"

namespace codelevel::report {

namespace {

namespace fs = std::filesystem;

// A study that declares it explains a cell of the table, before its runs are read.
struct Link {
  Study study;  // its declaration's source: the study file, else the store's definition
  ExplainsDeclaration declaration;
  bool has_runs = false;    // the store holds a run of it
  bool registered = false;  // the store registers it
};

// The study file reference/studies/<name>.toml, or "" if there is none.
std::string study_file(const std::string& name) {
  const std::string path = data_path("reference/studies/" + name + ".toml");
  std::error_code ec;
  return fs::is_regular_file(path, ec) ? path : "";
}

// Every study that declares it explains a cell of `table`: the store's registered studies, then
// the study files of reference/studies/ that the store does not register, by name.
std::map<std::string, Link> links_of(const StudyResults& table, std::vector<Note>& notes) {
  std::map<std::string, Link> out;
  const auto add = [&](Study study, bool registered, bool has_runs) {
    std::optional<ExplainsDeclaration> d = explains_declaration(study);
    if (!d || d->study != table.study.name) return;
    const std::string name = study.name;
    out[name] = Link{std::move(study), *d, has_runs, registered};
  };
  std::set<std::string> registered;
  const std::vector<results::RegisteredStudy> in_store =
      table.store_path.empty() ? std::vector<results::RegisteredStudy>{}
                               : results::registered_studies(table.store_path);
  for (const results::RegisteredStudy& r : in_store) {
    registered.insert(r.name);
    if (r.name == table.study.name) continue;
    const std::string file = study_file(r.name);
    if (!file.empty()) {
      add(results::load_study(file), true, r.has_runs);
      continue;
    }
    std::optional<Study> definition;
    try {
      definition =
          results::parse_study(r.definition, table.store_path + ":studies[" + r.name + "]");
    } catch (const InputError& e) {
      notes.push_back(UnparsedStudyNote{r.name, e.what()});
      continue;
    }
    add(std::move(*definition), true, r.has_runs);
  }
  std::error_code ec;
  std::set<fs::path> files;
  for (const auto& e : fs::directory_iterator(data_path("reference/studies"), ec)) {
    if (e.path().extension() == ".toml") files.insert(e.path());
  }
  for (const fs::path& f : files) {
    if (registered.count(f.stem().string())) continue;
    add(results::load_study(f.string()), false, false);
  }
  return out;
}

// The results of a linked study: its runs in the store, or its cells without runs.
std::shared_ptr<const StudyResults> results_of(const Link& l, const std::string& store_path) {
  if (l.has_runs) {
    return std::make_shared<const StudyResults>(load_study_results(store_path, l.study));
  }
  auto r = std::make_shared<StudyResults>();
  r->study = l.study;
  r->file_study = l.study;
  r->store_path = store_path;
  for (Cell& k : results::study_cells(l.study)) {
    r->cells.push_back({std::move(k), "", {}, 0, 0, {}, {}});
  }
  return r;
}

// `c` against the table's cell `ours`: shared runs, the Welch test against the table cell's
// agents (those not shared, if any are), the difference.
void compare_with_table(ExplainCell& c, const CellSummary& ours, stats::Score score, double alpha) {
  std::set<std::string> mine;
  for (const AgentRun& a : c.summary.cell->finished) mine.insert(a.run_id);
  std::vector<double> baseline;
  for (const AgentRun& a : ours.cell->finished) {
    if (mine.count(a.run_id)) {
      ++c.shared_runs;
      continue;
    }
    const double v = agent_score(a, score);
    if (!std::isnan(v)) baseline.push_back(v);
  }
  c.baseline_agents = baseline.size();
  if (!c.summary.ci || baseline.size() < kMinAgentsForCi) return;
  c.baseline_mean = stats::mean_of(baseline);
  c.welch = stats::welch_t_test(c.summary.scores, baseline);
  c.min_detectable = stats::welch_power(stats::arm_from_sample(c.summary.scores),
                                        stats::arm_from_sample(baseline), alpha, kDetectionPower)
                         .min_detectable;
  c.diff = c.summary.ci->mean - c.baseline_mean;
  c.rel_diff = c.baseline_mean != 0.0 ? c.diff / std::abs(c.baseline_mean) : NAN;
  c.moved = c.shared_runs == 0 && c.welch->p_value < alpha;
}

// The cells of a linked study that test its candidate: those sharing no run with the table.
std::vector<const ExplainCell*> testing_cells(const ExplainStudy& s) {
  std::vector<const ExplainCell*> out;
  for (const ExplainCell& c : s.cells) {
    if (c.shared_runs == 0) out.push_back(&c);
  }
  return out;
}

// Why the cells of `study` cannot differ from the table's cell `table` but in seeds: every
// configuration key by which a cell's runs differ from the table cell's is a switch that cannot
// act on either configuration (report/inert_switches.h). The reason of that switch, or, with
// several, "<key>: <reason>" joined by "; "; absent if some key can act, if no cell differs from
// the table's configuration at all, or if nothing has run.
std::optional<std::string> seeds_only_reason(const ExplainStudy& study, const CellResults& table,
                                             const std::vector<InertSwitch>& inert) {
  if (table.finished.empty()) return std::nullopt;
  const AgentRun& base = table.finished.front();
  std::map<std::string, std::string> reasons;  // differing key -> why it cannot act
  for (const ExplainCell& c : study.cells) {
    if (c.summary.cell->finished.empty()) continue;
    const AgentRun& run = c.summary.cell->finished.front();
    const std::vector<InertSwitch> own = inert_switches(run);
    for (const std::string& key : differing_config_keys(base, run)) {
      const auto is = [&](const InertSwitch& w) { return w.key == key; };
      const auto it = std::find_if(inert.begin(), inert.end(), is);
      if (it == inert.end() || std::none_of(own.begin(), own.end(), is)) return std::nullopt;
      reasons[key] = inert_reason_text(*it);
    }
  }
  if (reasons.empty()) return std::nullopt;
  if (reasons.size() == 1) return reasons.begin()->second;
  std::string why;
  for (const auto& [key, reason] : reasons) why += (why.empty() ? "" : "; ") + key + ": " + reason;
  return why;
}

}  // namespace

bool differs(Verdict v) { return v == Verdict::higher || v == Verdict::lower; }

ExplainedDifferences explain_differences(
    const StudyResults& results, const std::vector<CellSummary>& summaries,
    const std::vector<std::optional<PaperComparison>>& comparisons, stats::Score score,
    const stats::BootstrapParams& params, double alpha) {
  ExplainedDifferences out;
  std::map<std::string, Link> links = links_of(results, out.notes);
  std::map<std::string, std::size_t> summary_of;  // grid-free cell name -> summary index
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    if (summaries[i].cell->key.grid.empty()) summary_of[cell_string(summaries[i].cell->key)] = i;
  }
  for (const auto& [name, l] : links) {
    if (summary_of.count(l.declaration.cell) == 0) {
      out.notes.push_back(ExplainsMissingCellNote{name, l.declaration.cell});
    }
  }
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    if (!comparisons[i]) continue;
    // A cell a study declares it explains stays listed once its CI overlaps the paper's (it
    // differed at fewer agents), so what was tested about it stays in the report.
    const std::string name = cell_string(summaries[i].cell->key);
    const bool declared = std::any_of(links.begin(), links.end(), [&](const auto& kv) {
      return kv.second.declaration.cell == name;
    });
    if (!differs(comparisons[i]->verdict) && !declared) continue;
    ExplainedDifference d;
    d.ours = summaries[i];
    d.vs_paper = *comparisons[i];
    d.alpha = alpha;
    if (!summaries[i].cell->finished.empty()) {
      d.inert = inert_switches(summaries[i].cell->finished.front());
    }
    const std::string cell = cell_string(summaries[i].cell->key);
    for (const auto& [name, l] : links) {
      if (l.declaration.cell != cell) continue;
      ExplainStudy s{l.declaration, name, l.registered, results_of(l, results.store_path), {}, {}};
      for (const CellSummary& summary : summarize_cells(*s.results, score, params)) {
        ExplainCell c;
        c.summary = summary;
        c.vs_paper = compare_cell_with_paper(summary, d.vs_paper.paper);
        compare_with_table(c, d.ours, score, alpha);
        s.cells.push_back(std::move(c));
      }
      s.seeds_only = seeds_only_reason(s, *summaries[i].cell, d.inert);
      d.studies.push_back(std::move(s));
    }
    out.cells.push_back(std::move(d));
  }
  return out;
}

namespace {

// Adds x's sum of squared deviations from its mean and its degrees of freedom (n - 1), for
// pooling (from stats::arm_from_sample: se2 = ss / (n - 1) / n).
void add_spread(const std::vector<double>& x, double& ss, double& df) {
  if (x.size() < 2) return;
  const stats::ArmSummary a = stats::arm_from_sample(x);
  ss += a.se2 * a.n * a.df;
  df += a.df;
}

}  // namespace

ExplainedConclusion conclude_explained(const ExplainedDifference& d) {
  ExplainedConclusion e;
  e.cell = cell_string(d.ours.cell->key);
  e.detection_power = kDetectionPower;
  e.table_agents = d.ours.scores.size();
  double ss = 0.0, df = 0.0;  // pooled spread of the table's cell and the cells of `still`
  add_spread(d.ours.scores, ss, df);
  for (const ExplainStudy& s : d.studies) {
    if (s.seeds_only) {
      e.inert.push_back({s.declaration.candidate, s.name, *s.seeds_only});
      continue;
    }
    bool tested = false, to = false, from = false, ran = false;
    double lo = INFINITY, hi = 0.0;
    const std::vector<const ExplainCell*> cells = testing_cells(s);
    for (const ExplainCell* c : cells) {
      ran = ran || !c->summary.cell->finished.empty();
      tested = tested || c->welch.has_value();
      if (c->moved) (std::signbit(c->diff) != std::signbit(d.vs_paper.diff) ? to : from) = true;
      if (c->welch) lo = std::min(lo, c->min_detectable), hi = std::max(hi, c->min_detectable);
    }
    const std::string& what = s.declaration.candidate;
    if (to) e.toward.push_back(what);
    if (from) e.away.push_back(what);
    if (tested && !to && !from) {
      e.still.push_back(what);
      for (const ExplainCell* c : cells) add_spread(c->summary.scores, ss, df);
      e.detect_lo = std::min(e.detect_lo, lo);
      e.detect_hi = std::max(e.detect_hi, hi);
    }
    if (!tested) (ran || cells.empty() ? e.untestable : e.not_run).push_back(what);
  }
  for (const InertSwitch& w : d.inert) {
    const bool studied =
        std::any_of(d.studies.begin(), d.studies.end(), [&](const ExplainStudy& s) {
          return s.seeds_only &&
                 std::any_of(s.results->study.grid.begin(), s.results->study.grid.end(),
                             [&](const StudyGridAxis& a) { return a.key == w.key; });
        });
    if (!studied && w.paper_candidate) {
      e.inert.push_back({inert_candidate_text(w), "", inert_reason_text(w)});
    }
  }
  e.holm = d.vs_paper_test && d.vs_paper_family > 0;
  e.separated =
      d.vs_paper_test && (e.holm ? d.vs_paper_adjusted_p : d.vs_paper_test->p_value) < d.alpha;
  e.underpowered = !e.still.empty() && e.detect_lo > std::abs(d.vs_paper.diff);
  if (e.underpowered) {
    e.pooled_sd = std::sqrt(ss / df);
    if (d.ours.scores.size() >= kMinAgentsForCi) {
      const stats::ArmSummary table = stats::arm_from_sample(d.ours.scores);
      e.agents_needed =
          stats::agents_to_detect(d.vs_paper.diff, e.pooled_sd, table, d.alpha, kDetectionPower);
      if (e.agents_needed == 0) {
        e.equal_arms =
            stats::equal_arms_to_detect(d.vs_paper.diff, e.pooled_sd, d.alpha, kDetectionPower);
      }
    }
  }
  return e;
}

void add_other_scores(ExplainedDifferences& explained, const std::vector<CellSummary>& summaries,
                      const std::vector<ScoreDefinition>& definitions, stats::Score score) {
  for (ExplainedDifference& d : explained.cells) {
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      if (summaries[i].cell != d.ours.cell) continue;
      for (const ScoreDefinition& def : definitions) {
        if (def.score == score || i >= def.comparisons.size() || !def.comparisons[i]) continue;
        d.other_scores.emplace_back(def.score, def.comparisons[i]->verdict);
      }
    }
  }
}

}  // namespace codelevel::report
