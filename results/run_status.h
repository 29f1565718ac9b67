// The status of one run as a type: the four values runs.status holds (results/schema.sql's CHECK
// constraint) and their stored text. Code compares and writes statuses through this file only;
// SQL statements spell them in their text.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace codelevel::results {

// Where a run is in its life: planned, being trained, done, or given up.
enum class RunStatus { kPending, kRunning, kFinished, kFailed };

// Every status, in the order of its life.
inline constexpr std::array<RunStatus, 4> kAllRunStatuses = {
    RunStatus::kPending, RunStatus::kRunning, RunStatus::kFinished, RunStatus::kFailed};

// The text runs.status stores for `status` ("pending", "running", "finished", "failed").
std::string_view run_status_text(RunStatus status);

// The status whose stored text is `text`; nullopt for any other text.
std::optional<RunStatus> find_run_status(std::string_view text);

// The status whose stored text is `text`; throws InputError "unknown run status '<text>' (known:
// pending, running, finished, failed)" for any other text.
RunStatus parse_run_status(std::string_view text);

// Whether the stored text `text` is `status`.
bool is_status(std::string_view text, RunStatus status);

// Whether `status` ends a run (finished or failed): a sweep does not train it again unasked, a
// merge or import keeps one such copy.
bool is_terminal(RunStatus status);

// Whether the stored text `text` is a status that ends a run (false for unknown text).
bool is_terminal(std::string_view text);

}  // namespace codelevel::results
