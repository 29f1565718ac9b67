#include "results/foreign_agents.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include "common/error.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

// SB3's name of env k's monitor file: "<k>.monitor.csv"; -1 for any other name.
long env_index_of(const std::string& path) {
  static const std::regex kName(R"((\d{1,9})\.monitor\.csv)");
  std::smatch m;
  const std::string name = fs::path(path).filename().string();
  return std::regex_match(name, m, kName) ? std::stol(m[1].str()) : -1;
}

// The directory a file is in, as one text for every spelling of it.
std::string directory_of(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return (ec ? fs::path(path) : p).parent_path().string();
}

}  // namespace

ForeignGrouping parse_foreign_grouping(const std::string& text, const std::string& option) {
  if (text == "auto") return ForeignGrouping::automatic;
  if (text == "dir") return ForeignGrouping::dir;
  if (text == "file") return ForeignGrouping::file;
  throw InputError("unknown " + option + " '" + text + "' (auto, dir, file)");
}

ForeignAgent merge_vectorised_envs(const std::vector<ForeignLog>& envs) {
  ForeignAgent a;
  if (envs.size() == 1) {
    a.sources = {envs[0].source};
    a.env_id = envs[0].env_id;
    a.episodes = envs[0].episodes;
    return a;
  }
  const auto n = static_cast<std::int64_t>(envs.size());
  struct Ordered {
    double time;
    std::size_t env;
    ForeignEpisode episode;
  };
  std::vector<Ordered> all;
  bool timed = true;
  for (std::size_t k = 0; k < envs.size(); ++k) {
    const ForeignLog& log = envs[k];
    a.sources.push_back(log.source);
    if (!log.env_id.empty()) {
      if (!a.env_id.empty() && a.env_id != log.env_id) {
        throw InputError(log.source + ": its env_id '" + log.env_id + "' differs from the '" +
                         a.env_id + "' of " + a.sources.front() +
                         ", an env file of the same agent (--group-by file converts each file as "
                         "an agent of its own)");
      }
      a.env_id = log.env_id;
    }
    for (const ForeignEpisode& e : log.episodes) {
      ForeignEpisode merged = e;
      merged.end_step = e.end_step * n;
      const double t = e.time + log.t_start.value_or(0.0);
      timed = timed && std::isfinite(t);
      all.push_back({t, k, merged});
    }
  }
  std::stable_sort(all.begin(), all.end(), [timed](const Ordered& x, const Ordered& y) {
    if (timed && x.time != y.time) return x.time < y.time;
    if (x.episode.end_step != y.episode.end_step) return x.episode.end_step < y.episode.end_step;
    return x.env < y.env;
  });
  for (const Ordered& o : all) a.episodes.push_back(o.episode);
  return a;
}

std::vector<ForeignAgent> group_foreign_logs(const std::vector<ForeignLog>& logs,
                                             ForeignGrouping grouping, bool per_env,
                                             const std::string& option) {
  if (!per_env && grouping == ForeignGrouping::dir) {
    throw InputError(option +
                     " dir groups monitor files (one per env); this format's step already counts "
                     "every env of a run, so each file is one agent");
  }
  // The group key of each log ("" = a group of its own).
  std::vector<std::string> key(logs.size());
  if (per_env && grouping != ForeignGrouping::file) {
    std::map<std::string, int> numbered;
    for (const ForeignLog& l : logs) {
      if (env_index_of(l.source) >= 0) ++numbered[directory_of(l.source)];
    }
    for (std::size_t i = 0; i < logs.size(); ++i) {
      const std::string d = directory_of(logs[i].source);
      if (grouping == ForeignGrouping::dir ||
          (env_index_of(logs[i].source) >= 0 && numbered[d] > 1)) {
        key[i] = d;
      }
    }
  }
  std::vector<std::vector<ForeignLog>> groups;
  std::map<std::string, std::size_t> group_of;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (key[i].empty()) {
      groups.push_back({logs[i]});
      continue;
    }
    const auto [it, fresh] = group_of.emplace(key[i], groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(logs[i]);
  }
  std::vector<ForeignAgent> agents;
  for (auto& g : groups) {
    std::stable_sort(g.begin(), g.end(), [](const ForeignLog& x, const ForeignLog& y) {
      return env_index_of(x.source) < env_index_of(y.source);
    });
    agents.push_back(merge_vectorised_envs(g));
  }
  return agents;
}

}  // namespace codelevel::results
