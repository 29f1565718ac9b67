#include "results/ecosystem_export.h"

#include <cmath>
#include <utility>

#include "results/csv_text.h"

namespace codelevel::results {
namespace {

// The algorithm label of a run of `cell`.
std::string algorithm_of(const CellResults& cell, const AgentRun& run) {
  const std::string grid = grid_label(cell.key);
  return run.algo + (grid.empty() ? "" : " [" + grid + "]");
}

// `text` as a JSON string.
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += std::string("\\u00") + hex[u >> 4] + hex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// An ordered map of small size: keys in first-appearance order.
template <typename V>
V& entry(std::vector<std::pair<std::string, V>>& map, const std::string& key) {
  for (auto& [k, v] : map) {
    if (k == key) return v;
  }
  map.emplace_back(key, V{});
  return map.back().second;
}

}  // namespace

std::vector<AgentScore> agent_scores(const StudyResults& results,
                                     const std::vector<stats::Score>& scores) {
  std::vector<AgentScore> out;
  for (const stats::Score score : scores) {
    for (const CellResults& cell : results.cells) {
      for (const AgentRun& run : cell.finished) {
        const std::vector<double> last = last_episode_returns(run);
        const double v = stats::compute_score(score, {run.mean_returns, last});
        out.push_back({algorithm_of(cell, run), cell.key.env, run.run_id, run.seed,
                       std::string(stats::score_name(score)), v});
      }
    }
  }
  return out;
}

std::vector<CurvePoint> curve_points(const StudyResults& results) {
  std::vector<CurvePoint> out;
  for (const CellResults& cell : results.cells) {
    for (const AgentRun& run : cell.finished) {
      for (std::size_t k = 0; k < run.mean_returns.size(); ++k) {
        const std::int64_t n = k < run.episodes_per_iteration.size()
                                   ? run.episodes_per_iteration[k]
                                   : (run.mean_returns[k] == stats::kNoEpisodeSentinel ? 0 : 1);
        if (n == 0) continue;
        out.push_back({run.run_id, algorithm_of(cell, run), cell.key.env, run.seed,
                       static_cast<int>(k), k < run.env_steps.size() ? run.env_steps[k] : 0,
                       run.mean_returns[k], n});
      }
    }
  }
  return out;
}

std::string rliable_scores_json(const std::vector<AgentScore>& scores) {
  using Tasks = std::vector<std::pair<std::string, std::vector<double>>>;
  using Algorithms = std::vector<std::pair<std::string, Tasks>>;
  std::vector<std::pair<std::string, Algorithms>> tree;
  for (const AgentScore& s : scores) {
    entry(entry(entry(tree, s.score), s.algorithm), s.task).push_back(s.value);
  }
  std::string o = "{";
  for (std::size_t i = 0; i < tree.size(); ++i) {
    o += (i ? ",\n " : "\n ") + json_string(tree[i].first) + ": {";
    const Algorithms& algos = tree[i].second;
    for (std::size_t a = 0; a < algos.size(); ++a) {
      o += (a ? ",\n  " : "\n  ") + json_string(algos[a].first) + ": {";
      const Tasks& tasks = algos[a].second;
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        o += (t ? ",\n   " : "\n   ") + json_string(tasks[t].first) + ": [";
        for (std::size_t v = 0; v < tasks[t].second.size(); ++v) {
          const double x = tasks[t].second[v];
          o += (v ? ", " : "") + (std::isfinite(x) ? exact_number(x) : std::string("null"));
        }
        o += "]";
      }
      o += "}";
    }
    o += "}";
  }
  return o + "\n}\n";
}

std::string scores_csv(const std::vector<AgentScore>& scores) {
  std::string o = csv_record({"algorithm", "task", "run_id", "seed", "score", "value"});
  for (const AgentScore& s : scores) {
    o += csv_record({s.algorithm, s.task, s.run_id,
                     std::to_string(static_cast<std::uint64_t>(s.seed)), s.score,
                     std::isfinite(s.value) ? exact_number(s.value) : std::string()});
  }
  return o;
}

std::string curves_csv(const std::vector<CurvePoint>& points) {
  std::string o = csv_record(
      {"run_id", "algo", "env", "seed", "iteration", "env_step", "episodic_return", "episodes"});
  for (const CurvePoint& p : points) {
    o += csv_record({p.run_id, p.algorithm, p.task,
                     std::to_string(static_cast<std::uint64_t>(p.seed)),
                     std::to_string(p.iteration), std::to_string(p.env_step),
                     exact_number(p.episodic_return), std::to_string(p.episodes)});
  }
  return o;
}

}  // namespace codelevel::results
