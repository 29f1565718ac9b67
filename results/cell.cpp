#include "results/cell.h"

#include "results/study_points.h"

namespace codelevel::results {

std::string cell_string(const Cell& cell) {
  std::string s = cell.algo + "/" + cell.env;
  for (const auto& [k, v] : cell.grid) s += "/" + k + "=" + v;
  return s;
}

std::string grid_label(const Cell& cell) {
  std::string s;
  for (const auto& [k, v] : cell.grid) s += (s.empty() ? "" : ", ") + k + "=" + v;
  return s;
}

std::vector<Cell> study_cells(const Study& study) {
  const std::vector<StudyPoint> points = study_points(study);
  std::vector<Cell> cells;
  for (const std::string& algo : study.algos) {
    for (const std::string& env : study.envs) {
      for (const auto& p : points) cells.push_back(Cell{algo, env, p});
    }
  }
  return cells;
}

}  // namespace codelevel::results
