#include "common/numerics_version.h"

#include <toml++/toml.h>

#include <filesystem>
#include <set>

#include "common/data_path.h"
#include "common/error.h"
#include "common/input_file.h"

namespace codelevel {

std::vector<NumericsEquivalence> load_numerics_equivalences(const std::string& path) {
  std::vector<NumericsEquivalence> out;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return out;
  toml::table t;
  try {
    t = toml::parse(read_input_file(path, "equivalence file"), path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) +
                     ": malformed TOML: " + std::string(e.description()));
  }
  for (const auto& [k, node] : t) {
    if (k.str() != "equivalent") {
      throw InputError(path + ":" + std::to_string(node.source().begin.line) + ": unknown key '" +
                       std::string(k.str()) + "' (expected [[equivalent]] tables)");
    }
  }
  const toml::array* list = t["equivalent"].as_array();
  if (list == nullptr) return out;
  for (const auto& item : *list) {
    const std::string where = path + ":" + std::to_string(item.source().begin.line);
    const toml::table* e = item.as_table();
    if (e == nullptr) throw InputError(where + ": [[equivalent]] entries must be tables");
    NumericsEquivalence q;
    for (const auto& [k, node] : *e) {
      const std::string key(k.str());
      std::string* field = key == "version"   ? &q.version
                           : key == "same_as" ? &q.same_as
                           : key == "proof"   ? &q.proof
                                              : nullptr;
      if (field == nullptr) throw InputError(where + ": unknown key '" + key + "'");
      if (!node.is_string()) throw InputError(where + ": '" + key + "' must be a string");
      *field = node.as_string()->get();
    }
    if (q.version.empty() || q.same_as.empty() || q.proof.empty()) {
      throw InputError(where + ": an [[equivalent]] entry needs version, same_as and proof");
    }
    for (const auto& p : out) {
      if (p.version == q.version) {
        throw InputError(where + ": version '" + q.version + "' is listed twice");
      }
    }
    out.push_back(q);
  }
  for (const auto& q : out) {  // every chain must end
    std::set<std::string> seen{q.version};
    std::string v = q.same_as;
    while (true) {
      if (!seen.insert(v).second) {
        throw InputError(path + ": the equivalences of '" + q.version + "' form a cycle");
      }
      const NumericsEquivalence* next = nullptr;
      for (const auto& p : out) {
        if (p.version == v) next = &p;
      }
      if (next == nullptr) break;
      v = next->same_as;
    }
  }
  return out;
}

std::string canonical_numerics_version(const std::string& version,
                                       const std::vector<NumericsEquivalence>& equivalences) {
  std::string v = version;
  for (std::size_t hops = 0; hops <= equivalences.size(); ++hops) {
    const NumericsEquivalence* next = nullptr;
    for (const auto& p : equivalences) {
      if (p.version == v) next = &p;
    }
    if (next == nullptr) return v;
    v = next->same_as;
  }
  return v;  // unreachable for a loaded (cycle-free) list
}

std::string numerics_equivalences_path() {
  return data_path("reference/numerics-equivalences.toml");
}

const std::string& numerics_version() {
  static const std::string v = canonical_numerics_version(
      raw_numerics_version(), load_numerics_equivalences(numerics_equivalences_path()));
  return v;
}

}  // namespace codelevel
