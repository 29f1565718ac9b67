// The env ids codelevel knows and their constructors.
#include <functional>
#include <map>
#include <mutex>

#include "common/error.h"
#include "envs/task.h"
#include "envs/task_factories.h"

namespace codelevel {
namespace {

struct Entry {
  const char* id;
  std::function<std::unique_ptr<Task>()> make;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"Hopper-v2", [] { return make_hopper(GymVersion::kV2); }},
      {"Walker2d-v2", [] { return make_walker2d(GymVersion::kV2); }},
      {"Humanoid-v2", [] { return make_humanoid(GymVersion::kV2); }},
      {"Hopper-v4", [] { return make_hopper(GymVersion::kV4); }},
      {"Walker2d-v4", [] { return make_walker2d(GymVersion::kV4); }},
      {"Humanoid-v4", [] { return make_humanoid(GymVersion::kV4); }},
  };
  return entries;
}

}  // namespace

std::unique_ptr<Task> make_task(const std::string& id) {
  for (const auto& e : registry()) {
    if (id == e.id) return e.make();
  }
  std::string known;
  for (const auto& e : task_ids()) known += (known.empty() ? "" : ", ") + e;
  throw InputError("unknown env id '" + id + "' (known: " + known + ")");
}

const TaskInfo& task_info(const std::string& id) {
  static std::mutex mu;
  static std::map<std::string, TaskInfo> infos;
  std::lock_guard lock(mu);
  auto it = infos.find(id);
  if (it == infos.end()) it = infos.emplace(id, make_task(id)->info()).first;
  return it->second;
}

std::vector<std::string> task_ids() {
  std::vector<std::string> ids;
  for (const auto& e : registry()) ids.emplace_back(e.id);
  return ids;
}

}  // namespace codelevel
