#include "results/cell_versions.h"

#include <map>
#include <tuple>

#include "common/error.h"
#include "common/numerics_version.h"
#include "results/plain_text.h"
#include "results/run_identity.h"

namespace codelevel::results {
namespace {

// The recorded equivalences (read once).
const std::vector<NumericsEquivalence>& equivalences() {
  static const std::vector<NumericsEquivalence> e =
      load_numerics_equivalences(numerics_equivalences_path());
  return e;
}

std::string q(const std::string& text) { return "'" + escaped_text(text) + "'"; }

// " (<source>)", or "" for a row without a source.
std::string from(const CellMember& m) { return m.source.empty() ? "" : " (" + m.source + ")"; }

}  // namespace

std::vector<CellMember> stored_cell_members(const Db& db, const std::set<std::string>& studies,
                                            const std::string& source) {
  std::vector<CellMember> out;
  Stmt s(db,
         "SELECT m.cell, m.replicate, m.run_id, coalesce(r.numerics_version, '') FROM study_runs m "
         "LEFT JOIN runs r ON r.run_id = m.run_id WHERE m.study = ? ORDER BY m.cell, m.replicate");
  for (const std::string& study : studies) {
    s.reset();
    s.bind(1, study);
    while (s.step()) out.push_back({study, s.text(0), s.int64(1), s.text(2), s.text(3), source});
  }
  return out;
}

void check_cell_members(const std::vector<CellMember>& members, const std::string& what) {
  std::map<std::pair<std::string, std::string>, const CellMember*> version_of;  // canonical
  for (const CellMember& m : members) {
    if (m.numerics_version.empty()) continue;
    const auto [it, added] = version_of.emplace(std::make_pair(m.study, m.cell), &m);
    if (added) continue;
    const CellMember& first = *it->second;
    if (canonical_numerics_version(first.numerics_version, equivalences()) !=
        canonical_numerics_version(m.numerics_version, equivalences())) {
      throw InputError(what + ": study " + q(m.study) + ", cell " + q(m.cell) +
                       " would hold runs of numerics version " + q(first.numerics_version) +
                       from(first) + " and " + q(m.numerics_version) + from(m) +
                       "; a cell holds runs of one numerics version, nothing was written");
    }
  }
  // A foreign run in a cell of a study of ours would be reported as ours (the tables do not tell).
  std::map<std::string, const CellMember*> ours, foreign;  // study -> a run of each kind
  for (const CellMember& m : members) {
    if (m.numerics_version.empty()) continue;
    (is_foreign_version(m.numerics_version) ? foreign : ours).emplace(m.study, &m);
  }
  for (const auto& [study, f] : foreign) {
    const auto o = ours.find(study);
    if (o == ours.end()) continue;
    const auto at = [](const CellMember& m) {
      return " (cell " + q(m.cell) + (m.source.empty() ? "" : ", " + m.source) + ")";
    };
    throw InputError(what + ": study " + q(study) + " would list the foreign run " + q(f->run_id) +
                     at(*f) + " beside our run " + q(o->second->run_id) + at(*o->second) +
                     "; a study holds our runs or another implementation's, nothing was written");
  }
  std::map<std::pair<std::string, std::string>, const CellMember*> cell_of;  // (study, run)
  for (const CellMember& m : members) {
    const auto [it, added] = cell_of.emplace(std::make_pair(m.study, m.run_id), &m);
    if (added || (it->second->cell == m.cell && it->second->replicate == m.replicate)) continue;
    throw InputError(what + ": study " + q(m.study) + " lists run " + q(m.run_id) + " as cell " +
                     q(it->second->cell) + ", replicate " + std::to_string(it->second->replicate) +
                     from(*it->second) + " and as cell " + q(m.cell) + ", replicate " +
                     std::to_string(m.replicate) + from(m) + "; nothing was written");
  }
  std::map<std::tuple<std::string, std::string, std::int64_t>, const CellMember*> run_of;
  for (const CellMember& m : members) {
    const auto [it, added] = run_of.emplace(std::make_tuple(m.study, m.cell, m.replicate), &m);
    if (added || it->second->run_id == m.run_id) continue;
    throw InputError(what + ": study " + q(m.study) + ", cell " + q(m.cell) + ", replicate " +
                     std::to_string(m.replicate) + " is run " + q(it->second->run_id) +
                     from(*it->second) + " and run " + q(m.run_id) + from(m) +
                     "; nothing was written");
  }
}

}  // namespace codelevel::results
