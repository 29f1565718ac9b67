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

// The power at which a comparison's detectable difference is stated.
constexpr double kDetectionPower = 0.8;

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

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& x : items) out += (out.empty() ? "" : ", ") + x;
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
      reasons[key] = it->reason;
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

std::vector<doc::Block> explained_differences_method(double alpha) {
  doc::List shown;
  shown.items.push_back({fmt::format("its mean [{:g}% CI] (n);", (1.0 - alpha) * 100.0)});
  shown.items.push_back({"its verdict against the paper's CI;"});
  shown.items.push_back({fmt::format(
      "its difference to this table's cell, with a two-sided Welch t-test (p < {:g} counts as "
      "moving the score, not corrected for the number of cells tested).",
      alpha)});
  return {doc::Paragraph{fmt::format(
              "Below is each cell whose {:g}% CI excludes the paper's, and each cell a study "
              "declares it explains ([report] explains) after its CI has come to overlap the "
              "paper's. Under each are those studies and each of their cells, with:",
              (1.0 - alpha) * 100.0)},
          std::move(shown),
          doc::Paragraph{"A cell that shares runs with the table's cell runs the table's own "
                         "configuration. It is tested against the table cell's other agents only "
                         "(independent samples) and does not count as a candidate's effect."}};
}

std::string difference_text(const ExplainedDifference& d) {
  return fmt::format("{}: ours {}, paper {}: {}", cell_string(d.ours.cell->key),
                     cell_summary_text(d.ours), paper_cell_text(d.vs_paper.paper),
                     comparison_text(d.vs_paper));
}

std::string explain_study_text(const ExplainStudy& s) {
  std::string t =
      s.name + (s.registered ? "" : " (not in the store)") + ", testing " + s.declaration.candidate;
  if (s.seeds_only) {
    t += ". It cannot act on this cell (" + *s.seeds_only +
         "), so its cells differ in seeds only and it is no test of the candidate.";
  }
  return t;
}

std::string explain_cell_text(const ExplainCell& c) {
  const CellResults& k = *c.summary.cell;
  std::string s = cell_string(k.key) + ": ";
  if (k.finished.empty()) {
    s += "not yet run";
    if (k.failed > 0) s += fmt::format(" ({} failed)", k.failed);
    return s + ".";
  }
  s += cell_summary_text(c.summary);
  if (c.summary.excluded) s += " (" + *c.summary.excluded + ")";
  s += ".";
  if (c.vs_paper) s += " Against the paper's CI: " + comparison_text(*c.vs_paper) + ".";
  std::string against = "the table's cell";
  if (c.shared_runs > 0) {
    s += fmt::format(" Shares {} of its {} runs with the table's cell (its configuration).",
                     c.shared_runs, k.finished.size());
    against = "the table cell's other agents";
  }
  if (!c.welch) {
    return s + fmt::format(" Not tested against {} (n={}): fewer than 2 agents on a side.", against,
                           c.baseline_agents);
  }
  s += fmt::format(
      " Against {}, {} (n={}): {} ({}), Welch t-test p = {:.3g} (detects {} with {:g}% power)",
      against, fmt_int(c.baseline_mean), c.baseline_agents, fmt_signed_int(c.diff),
      fmt_percent(c.rel_diff), c.welch->p_value, fmt_int(c.min_detectable),
      kDetectionPower * 100.0);
  return s + (c.moved ? ": moved the score." : ".");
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

// How many agents a candidate arm would need to detect the difference to the paper against the
// table's cell with kDetectionPower, planning with `sd` (score units), as sentences after a
// space; empty below 2 agents.
std::string agents_needed(const ExplainedDifference& d, double sd) {
  if (d.ours.scores.size() < kMinAgentsForCi) return "";
  const stats::ArmSummary table = stats::arm_from_sample(d.ours.scores);
  const int n = stats::agents_to_detect(d.vs_paper.diff, sd, table, d.alpha, kDetectionPower);
  if (n == 0) {
    const int each = stats::equal_arms_to_detect(d.vs_paper.diff, sd, d.alpha, kDetectionPower);
    return fmt::format(
        " At the pooled sd {} of the table's and the candidates' agents, no candidate arm would be "
        "powered for it against the table cell's {} agents alone (their standard error is too "
        "large). {}",
        fmt_int(sd), table.n,
        each > 0
            ? fmt::format("The table's cell and a candidate would need about {} agents each.", each)
            : std::string("No feasible number of agents would be powered for it."));
  }
  return fmt::format(
      " At the pooled sd {} of the table's and the candidates' agents, a candidate arm would need "
      "about {} agents against the table cell's {} to be powered for it.",
      fmt_int(sd), n, table.n);
}

// `text` with its first letter upper-case.
std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 32);
  return text;
}

// A list item `label` with one nested item per name.
doc::ListItem group(std::string label, const std::vector<std::string>& names) {
  doc::ListItem g{std::move(label)};
  for (const std::string& name : names) g.items.push_back({name});
  return g;
}

}  // namespace

doc::ListItem explained_conclusion(const ExplainedDifference& d) {
  const std::string cell = cell_string(d.ours.cell->key);
  std::vector<std::string> toward, away, still, not_run, untestable;
  double detect_lo = INFINITY, detect_hi = 0.0;  // over the comparisons of `still`
  double ss = 0.0, df = 0.0;  // pooled spread of the table's cell and the cells of `still`
  add_spread(d.ours.scores, ss, df);
  std::vector<std::string> inert;  // candidates that cannot act on the cell's configuration
  for (const ExplainStudy& s : d.studies) {
    if (s.seeds_only) {
      inert.push_back(s.declaration.candidate + " (its study " + s.name +
                      " compares seeds only: " + *s.seeds_only + ")");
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
    if (to) toward.push_back(what);
    if (from) away.push_back(what);
    if (tested && !to && !from) {
      still.push_back(what);
      for (const ExplainCell* c : cells) add_spread(c->summary.scores, ss, df);
      detect_lo = std::min(detect_lo, lo);
      detect_hi = std::max(detect_hi, hi);
    }
    if (!tested) (ran || cells.empty() ? untestable : not_run).push_back(what);
  }
  for (const InertSwitch& w : d.inert) {
    const bool studied =
        std::any_of(d.studies.begin(), d.studies.end(), [&](const ExplainStudy& s) {
          return s.seeds_only &&
                 std::any_of(s.results->study.grid.begin(), s.results->study.grid.end(),
                             [&](const StudyGridAxis& a) { return a.key == w.key; });
        });
    if (!studied && w.paper_candidate) {
      inert.push_back(w.candidate + " (not tested: " + w.reason + ")");
    }
  }
  const std::string p = fmt::format("Welch p < {:g}", d.alpha);
  const bool holm = d.vs_paper_test && d.vs_paper_family > 0;
  const bool separated =
      d.vs_paper_test && (holm ? d.vs_paper_adjusted_p : d.vs_paper_test->p_value) < d.alpha;
  // "p = 0.024", and under Holm ", Holm-adjusted over the 12 cells checked p = 0.29".
  const auto p_text = [&d, holm] {
    std::string t = fmt::format("p = {:.2g}", d.vs_paper_test->p_value);
    if (holm) {
      t += fmt::format(", Holm-adjusted over the {} cells checked p = {:.2g}", d.vs_paper_family,
                       d.vs_paper_adjusted_p);
    }
    return t;
  };
  doc::ListItem out;
  std::vector<doc::ListItem>& items = out.items;
  if (!differs(d.vs_paper.verdict) && !separated) {
    // No difference is left to explain: say so, and what the studies found.
    out.text =
        doc::strong(fmt::format("{}: {} now ({}), so no difference is left to explain.", cell,
                                verdict_text(d.vs_paper.verdict), fmt_signed_int(d.vs_paper.diff)));
    if (d.vs_paper_test && d.vs_paper_test->p_value < d.alpha) {
      items.push_back({fmt::format(
          "A Welch test against the paper's mean and CI separates them only before the "
          "correction for the {} cells checked ({}).",
          d.vs_paper_family, p_text())});
    } else if (d.vs_paper_test) {
      items.push_back({fmt::format(
          "A Welch test against the paper's mean and CI does not separate them ({}).", p_text())});
    }
    std::vector<std::string> tested = still;
    tested.insert(tested.end(), away.begin(), away.end());
    std::vector<std::string> rest = untestable;
    rest.insert(rest.end(), not_run.begin(), not_run.end());
    if (!toward.empty()) items.push_back(group("Toward the paper's value (" + p + "):", toward));
    if (!tested.empty()) {
      items.push_back(group("Tested without moving the score toward it (no " + p + "):", tested));
    }
    if (!rest.empty()) items.push_back(group("Not tested:", rest));
    if (!inert.empty()) items.push_back(group("Cannot act on this cell's configuration:", inert));
    return out;
  }
  const std::string status = !toward.empty() ? "moved toward the paper's value (" + p + ")"
                             : !still.empty() || !away.empty()
                                 ? "unexplained by the tested candidates"
                                 : "no candidate tested yet";
  out.text = doc::strong(cell + ": " + status + ".");
  if (separated) {
    // The CIs overlap but the means still differ: the difference stays open.
    const stats::WelchPower& w = *d.vs_paper_test;
    items.push_back({fmt::format(
        "{} now, but a Welch test against the paper's mean and CI still separates them ({} [{}, "
        "{}], {}).",
        capitalised(verdict_text(d.vs_paper.verdict)), fmt_signed_int(w.diff),
        fmt_signed_int(w.ci_lo), fmt_signed_int(w.ci_hi), p_text())});
  }
  if (!toward.empty()) items.push_back(group("Moved toward it by changing:", toward));
  if (!still.empty()) {
    doc::ListItem without = group("Tested without effect (no " + p + "):", still);
    const std::string range =
        fmt_int(detect_lo) == fmt_int(detect_hi)
            ? fmt_int(detect_lo)
            : fmt_int(detect_lo) + " (to " + fmt_int(detect_hi) + ", by candidate)";
    std::string size = fmt::format(
        "With {:g}% power {} detect differences of at least {}.", kDetectionPower * 100.0,
        still.size() == 1 ? "its comparisons" : "their comparisons", range);
    if (detect_lo > std::abs(d.vs_paper.diff)) {
      size += fmt::format(
          " None is powered for an effect the size of the difference to the paper ({}).",
          fmt_signed_int(d.vs_paper.diff));
      size += agents_needed(d, std::sqrt(ss / df));
    } else {
      size += fmt::format(" The difference to the paper is {}.", fmt_signed_int(d.vs_paper.diff));
    }
    without.paragraphs.push_back({size});
    items.push_back(std::move(without));
  }
  if (!away.empty()) {
    items.push_back(group("Moved away from the paper's value (" + p + ") by changing:", away));
  }
  if (!untestable.empty()) {
    items.push_back(group(
        "Not tested (fewer than 2 agents, or no cell but the table's configuration):", untestable));
  }
  if (!not_run.empty()) items.push_back(group("Not yet run:", not_run));
  if (!inert.empty()) items.push_back(group("Cannot act on this cell's configuration:", inert));
  if (!d.other_scores.empty()) {
    std::vector<std::string> verdicts;
    for (const auto& [score, verdict] : d.other_scores) {
      verdicts.push_back(std::string(stats::score_name(score)) + " " + verdict_text(verdict));
    }
    items.push_back(
        {"The same agents under the other score definitions: " + joined(verdicts) + "."});
  }
  return out;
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
