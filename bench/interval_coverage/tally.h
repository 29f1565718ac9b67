// Hit counts of simulated intervals: one row per (interval kind, study, target), in the order
// first seen, for the Markdown table of codelevel_interval_coverage.
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <string>

namespace codelevel::bench {

// Hits and widths of one interval kind on one target.
struct Tally {
  std::string kind, study, target;
  double truth = 0.0;  // the true value, in the statistic's units
  int hits = 0, total = 0;
  double width_sum = 0.0;  // sum of hi - lo, the statistic's units
  std::string note;        // extra text for the row (e.g. pointwise coverage of a band)
  int datasets = 0;  // simulated data sets behind `total` when a data set adds several (a band's
                     // points); 0: one each. The printed se uses it (points are correlated).
  // Counts one simulated interval [lo, hi].
  void add(double lo, double hi) {
    ++total;
    hits += (lo <= truth && truth <= hi) ? 1 : 0;
    width_sum += hi - lo;
  }
  // Counts one simulated outcome that is a hit or not (a band, a verdict), with its width.
  void add_hit(bool hit, double width = 0.0) {
    ++total;
    hits += hit ? 1 : 0;
    width_sum += width;
  }
};

// The rows, keyed by kind, study and target.
class Tallies {
 public:
  // The row of (kind, study, target), created with `truth` if new.
  Tally& at(const std::string& kind, const std::string& study, const std::string& target,
            double truth) {
    const std::string key = kind + "|" + study + "|" + target;
    auto it = index_.find(key);
    if (it == index_.end()) {
      it = index_.emplace(key, rows_.size()).first;
      Tally t;
      t.kind = kind;
      t.study = study;
      t.target = target;
      t.truth = truth;
      rows_.push_back(t);
    }
    return rows_[it->second];
  }
  // Every row in the order first seen.
  const std::deque<Tally>& rows() const { return rows_; }

 private:
  std::map<std::string, std::size_t> index_;
  std::deque<Tally> rows_;  // a deque: references from at() stay valid as rows are added
};

}  // namespace codelevel::bench
