#include "results/registered_studies.h"

#include "common/error.h"
#include "results/read_only_open.h"
#include "results/sqlite.h"

namespace codelevel::results {

namespace {

// Whether a study has runs, by the rule of load_study_results: the study_runs rows of the study
// if the table lists it, else the runs whose runs.study names it.
constexpr const char* kWithMembership =
    "SELECT s.name, s.definition, CASE WHEN EXISTS (SELECT 1 FROM study_runs m WHERE m.study = "
    "s.name) THEN EXISTS (SELECT 1 FROM study_runs m JOIN runs r ON r.run_id = m.run_id WHERE "
    "m.study = s.name) ELSE EXISTS (SELECT 1 FROM runs r WHERE r.study = s.name) END "
    "FROM studies s ORDER BY s.name";
constexpr const char* kWithoutMembership =
    "SELECT s.name, s.definition, EXISTS (SELECT 1 FROM runs r WHERE r.study = s.name) "
    "FROM studies s ORDER BY s.name";

}  // namespace

std::vector<RegisteredStudy> registered_studies(const std::string& store_path) {
  std::vector<RegisteredStudy> out;
  try {
    const Db db = open_read_only(store_path);
    Stmt t(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'study_runs'");
    const bool membership = t.step() && t.int64(0) > 0;
    Stmt s(db, membership ? kWithMembership : kWithoutMembership);
    while (s.step()) out.push_back({s.text(0), s.text(1), s.int64(2) != 0});
  } catch (const StoreError& e) {
    throw InputError("store " + store_path + ": cannot read its studies (" + e.what() + ")");
  }
  return out;
}

}  // namespace codelevel::results
