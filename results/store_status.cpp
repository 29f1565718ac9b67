#include "results/store_status.h"

#include <algorithm>
#include <map>
#include <optional>

#include "results/cell.h"
#include "results/statement_rows.h"
#include "results/store_connection.h"
#include "results/study.h"

namespace codelevel::results {
namespace {

// The stored definition of `study`, or none when the store has none that parses.
std::optional<Study> stored_definition(const Db& db, const std::string& study) {
  Stmt d(db, "SELECT definition FROM studies WHERE name = ?");
  d.bind(1, study);
  if (!d.step()) return std::nullopt;
  try {
    return parse_study(d.text(0), "store study '" + study + "'");
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The cells of one study in `rows` completed by its plan: each counted at least at the
// definition's agents per cell (the missing ones absent), the plan's cells without a row added,
// plan order first.
std::vector<CellStatus> against_plan(std::vector<CellStatus> rows, const Study& plan) {
  std::map<std::string, std::size_t> index;
  const std::vector<Cell> cells = study_cells(plan);
  for (std::size_t i = 0; i < cells.size(); ++i) index.emplace(cell_string(cells[i]), i);
  std::vector<std::optional<CellStatus>> ordered(cells.size());
  std::vector<CellStatus> extra;
  for (CellStatus& c : rows) {
    const auto it = index.find(c.cell);
    if (it == index.end()) {
      extra.push_back(std::move(c));
      continue;
    }
    if (c.planned < plan.agents) {
      c.absent += plan.agents - c.planned;
      c.planned = plan.agents;
    }
    ordered[it->second] = std::move(c);
  }
  std::vector<CellStatus> out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (ordered[i]) {
      out.push_back(std::move(*ordered[i]));
      continue;
    }
    CellStatus c;
    c.study = plan.name;
    c.cell = cell_string(cells[i]);
    c.planned = plan.agents;
    c.absent = plan.agents;
    out.push_back(std::move(c));
  }
  for (CellStatus& c : extra) out.push_back(std::move(c));
  return out;
}

// Every row of `sql` for `study` (every study if empty; `sql` takes it as both of its
// parameters), each read by `read`.
template <typename Row>
std::vector<Row> rows_for_study(const Db& db, const std::string& sql, const std::string& study,
                                Row (*read)(const Stmt&)) {
  Stmt s(db, sql);
  s.bind_all(study, study);
  return statement_rows(s, read);
}

// One row of cell_status's query: study, cell, order, then the counts from column 3 on.
CellStatus cell_status_row(const Stmt& s) {
  CellStatus c;
  c.study = s.text(0);
  c.cell = s.text(1);
  c.planned = static_cast<int>(s.int64(3));
  c.finished = static_cast<int>(s.int64(4));
  c.failed = static_cast<int>(s.int64(5));
  c.running = static_cast<int>(s.int64(6));
  c.pending = static_cast<int>(s.int64(7));
  c.absent = static_cast<int>(s.int64(8));
  return c;
}

// One row of run_rows's query, in RunStatusRow's order of reading.
RunStatusRow run_status_row(const Stmt& s) {
  RunStatusRow r;
  r.study = s.text(0);
  r.cell = s.text(1);
  r.replicate = static_cast<int>(s.int64(2));
  r.run_id = s.text(3);
  r.seed = static_cast<unsigned long long>(s.int64(4));
  r.status = s.text(5);
  r.failure_reason = s.text(6);
  r.host = s.text(7);
  r.iterations_done = static_cast<int>(s.int64(8));
  r.seconds = s.real(9);
  return r;
}

}  // namespace

std::vector<CellStatus> cell_status(const Store& store, const std::string& study) {
  const Db& db = store_connection(store);
  const std::vector<CellStatus> out = rows_for_study(
      db,
      "SELECT sr.study, sr.cell, min(sr.rowid) AS ord, count(*), "
      "sum(r.status = 'finished'), sum(r.status = 'failed'), sum(r.status = 'running'), "
      "sum(r.status = 'pending'), sum(r.run_id IS NULL) "
      "FROM study_runs sr LEFT JOIN runs r ON r.run_id = sr.run_id "
      "WHERE ? = '' OR sr.study = ? GROUP BY sr.study, sr.cell ORDER BY sr.study, ord",
      study, cell_status_row);
  // Each study's cells against its plan, studies in the order the rows gave them.
  std::vector<CellStatus> planned;
  for (std::size_t i = 0; i < out.size();) {
    std::size_t j = i;
    while (j < out.size() && out[j].study == out[i].study) ++j;
    std::vector<CellStatus> rows(out.begin() + static_cast<std::ptrdiff_t>(i),
                                 out.begin() + static_cast<std::ptrdiff_t>(j));
    const std::optional<Study> plan = stored_definition(db, out[i].study);
    if (plan) rows = against_plan(std::move(rows), *plan);
    planned.insert(planned.end(), rows.begin(), rows.end());
    i = j;
  }
  return planned;
}

std::vector<RunStatusRow> run_rows(const Store& store, const std::string& study) {
  return rows_for_study(
      store_connection(store),
      "SELECT sr.study, sr.cell, sr.replicate, r.run_id, r.seed, r.status, "
      "coalesce(r.failure_reason, ''), coalesce(r.host, ''), r.iterations_done, "
      "coalesce(r.seconds, 0) FROM study_runs sr JOIN runs r ON r.run_id = sr.run_id "
      "WHERE ? = '' OR sr.study = ? ORDER BY sr.study, sr.rowid",
      study, run_status_row);
}

int superseded_runs(const Store& store, const std::string& study) {
  const Db& db = store_connection(store);
  Stmt s(db,
         "SELECT count(*) FROM runs r WHERE r.study = ? AND NOT EXISTS "
         "(SELECT 1 FROM study_runs sr WHERE sr.study = r.study AND sr.run_id = r.run_id)");
  s.bind(1, study);
  s.step();
  return static_cast<int>(s.int64(0));
}

}  // namespace codelevel::results
