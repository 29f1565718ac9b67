#include "results/run_status.h"

#include "common/error.h"
#include "common/printable.h"

namespace codelevel::results {

std::string_view run_status_text(RunStatus status) {
  switch (status) {
    case RunStatus::kPending:
      return "pending";
    case RunStatus::kRunning:
      return "running";
    case RunStatus::kFinished:
      return "finished";
    case RunStatus::kFailed:
      return "failed";
  }
  return "";
}

std::optional<RunStatus> find_run_status(std::string_view text) {
  for (RunStatus s : kAllRunStatuses) {
    if (run_status_text(s) == text) return s;
  }
  return std::nullopt;
}

RunStatus parse_run_status(std::string_view text) {
  if (const auto s = find_run_status(text)) return *s;
  std::string known;
  for (RunStatus s : kAllRunStatuses) {
    known += (known.empty() ? "" : ", ") + std::string(run_status_text(s));
  }
  throw InputError("unknown run status '" + printable(text) + "' (known: " + known + ")");
}

bool is_status(std::string_view text, RunStatus status) { return text == run_status_text(status); }

bool is_terminal(RunStatus status) {
  return status == RunStatus::kFinished || status == RunStatus::kFailed;
}

bool is_terminal(std::string_view text) {
  const std::optional<RunStatus> s = find_run_status(text);
  return s && is_terminal(*s);
}

}  // namespace codelevel::results
