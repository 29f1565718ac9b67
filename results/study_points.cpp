#include "results/study_points.h"

namespace codelevel::results {

std::vector<StudyPoint> study_points(const Study& study) {
  if (study.design) return design_points(*study.design);
  std::vector<StudyPoint> points{{}};
  for (const StudyGridAxis& axis : study.grid) {
    std::vector<StudyPoint> next;
    for (const StudyPoint& p : points) {
      for (const std::string& v : axis.values) {
        StudyPoint q = p;
        q.emplace_back(axis.key, v);
        next.push_back(std::move(q));
      }
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace codelevel::results
