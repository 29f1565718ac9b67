#include "harness/shard.h"

#include <cerrno>
#include <cstdlib>

#include "common/error.h"

namespace codelevel::harness {
namespace {

bool parse_positive(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  out = std::atoi(s.c_str());
  return true;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_positive(text.substr(0, slash), s.index) ||
      !parse_positive(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 ||
      s.index > s.count) {
    throw InputError("--shard expects K/N with 1 <= K <= N, got '" + text + "'");
  }
  return s;
}

bool in_shard(int index, const Shard& shard) { return index % shard.count + 1 == shard.index; }

std::vector<PlannedRun> select_shard(const std::vector<PlannedRun>& plan, const Shard& shard) {
  std::vector<PlannedRun> out;
  for (const auto& r : plan) {
    if (in_shard(r.index, shard)) out.push_back(r);
  }
  return out;
}

}  // namespace codelevel::harness
