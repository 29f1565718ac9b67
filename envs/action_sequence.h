// Open-loop action sequences for replaying a task: ZERO, SIN, or rows of a CSV file.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace codelevel {

// A deterministic open-loop action source.
class ActionSequence {
 public:
  // Parses "zero", "sin" or a CSV path (one row per env step, act_dim numeric columns; a UTF-8 BOM
  // is ignored, and the first line is a header only if none of its cells is a number, so a typo in
  // the first data row is an error, not a dropped row); throws InputError naming file and line.
  static ActionSequence parse(const std::string& spec, const std::vector<double>& action_high);

  // The action for 0-based env step t, or nullopt when a CSV sequence has run out.
  std::optional<std::vector<double>> at(int t) const;

  // Description for logs: "zero", "sin" or the file name.
  const std::string& name() const { return name_; }

 private:
  enum class Kind { kZero, kSin, kTable };
  Kind kind_ = Kind::kZero;
  std::string name_;
  std::vector<double> high_;               // upper action bounds (act_dim)
  std::vector<std::vector<double>> rows_;  // CSV actions (steps x act_dim)
};

}  // namespace codelevel
