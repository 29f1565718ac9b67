#include "bench/interval_coverage/score_labels.h"

#include <fstream>

#include "common/error.h"

namespace codelevel::bench {

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

void for_each_score_row(const std::string& path,
                        const std::function<void(const std::vector<std::string>&)>& row) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open " + path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != 6) throw InputError(path + ": malformed row: " + line);
    row(f);
  }
}

std::map<std::string, std::string> label_values(const std::string& label) {
  std::map<std::string, std::string> out;
  const auto open = label.find('['), close = label.rfind(']');
  if (open == std::string::npos || close == std::string::npos) return out;
  const std::string body = label.substr(open + 1, close - open - 1);
  std::size_t start = 0;
  while (start < body.size()) {
    std::size_t end = body.find(", ", start);
    if (end == std::string::npos) end = body.size();
    const std::string kv = body.substr(start, end - start);
    const auto eq = kv.find('=');
    if (eq != std::string::npos) out[kv.substr(0, eq)] = kv.substr(eq + 1);
    start = end + 2;
  }
  return out;
}

}  // namespace codelevel::bench
