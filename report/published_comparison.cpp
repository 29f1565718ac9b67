#include "report/published_comparison.h"

#include <map>

namespace codelevel::report {

std::vector<PublishedRow> published_rows(const StudyResults& results,
                                         const std::vector<stats::PublishedSource>& sources,
                                         const stats::BootstrapParams& params) {
  // One summary per score definition the sources use, each over every cell of the study.
  std::map<stats::Score, std::vector<CellSummary>> by_score;
  for (const stats::PublishedSource& s : sources) {
    if (!by_score.count(s.score)) by_score[s.score] = summarize_cells(results, s.score, params);
  }
  std::vector<PublishedRow> rows;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const stats::PublishedSource& src = sources[i];
    for (const std::string& algo : results.study.algos) {
      const auto a = src.results.find(algo);
      if (a == src.results.end()) continue;
      for (const std::string& env : results.study.envs) {
        const auto e = a->second.find(env);
        if (e == a->second.end()) continue;
        for (const CellSummary& s : by_score.at(src.score)) {
          const Cell& key = s.cell->key;
          if (key.algo != algo || key.env != env || !key.grid.empty() || !s.mean) continue;
          PublishedRow row{i, algo, env, e->second, s, PublishedPlace::no_ci};
          if (s.ci) {
            row.place = e->second.mean > s.ci->hi   ? PublishedPlace::above
                        : e->second.mean < s.ci->lo ? PublishedPlace::below
                                                    : PublishedPlace::inside;
          }
          rows.push_back(std::move(row));
        }
      }
    }
  }
  return rows;
}

}  // namespace codelevel::report
