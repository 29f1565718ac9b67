#include "results/store_status.h"

#include "results/store_connection.h"

namespace codelevel::results {

std::vector<CellStatus> cell_status(const Store& store, const std::string& study) {
  const Db& db = store_connection(store);
  Stmt s(db,
         "SELECT sr.study, sr.cell, min(sr.rowid) AS ord, count(*), "
         "sum(r.status = 'finished'), sum(r.status = 'failed'), sum(r.status = 'running'), "
         "sum(r.status = 'pending'), sum(r.run_id IS NULL) "
         "FROM study_runs sr LEFT JOIN runs r ON r.run_id = sr.run_id "
         "WHERE ? = '' OR sr.study = ? GROUP BY sr.study, sr.cell ORDER BY sr.study, ord");
  s.bind_all(study, study);
  std::vector<CellStatus> out;
  while (s.step()) {
    CellStatus c;
    c.study = s.text(0);
    c.cell = s.text(1);
    c.planned = static_cast<int>(s.int64(3));
    c.finished = static_cast<int>(s.int64(4));
    c.failed = static_cast<int>(s.int64(5));
    c.running = static_cast<int>(s.int64(6));
    c.pending = static_cast<int>(s.int64(7));
    c.absent = static_cast<int>(s.int64(8));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<RunStatusRow> run_rows(const Store& store, const std::string& study) {
  const Db& db = store_connection(store);
  Stmt s(db,
         "SELECT sr.study, sr.cell, sr.replicate, r.run_id, r.seed, r.status, "
         "coalesce(r.failure_reason, ''), coalesce(r.host, ''), r.iterations_done, "
         "coalesce(r.seconds, 0) FROM study_runs sr JOIN runs r ON r.run_id = sr.run_id "
         "WHERE ? = '' OR sr.study = ? ORDER BY sr.study, sr.rowid");
  s.bind_all(study, study);
  std::vector<RunStatusRow> out;
  while (s.step()) {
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
    out.push_back(std::move(r));
  }
  return out;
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
