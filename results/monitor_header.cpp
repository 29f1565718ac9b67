#include "results/monitor_header.h"

#include <cctype>
#include <cstdlib>

#include "common/error.h"

namespace codelevel::results {
namespace {

// A reader of the header's flat JSON object: string, number, null, true, false values (nested
// values are skipped by bracket depth; the Monitor writes none the conversion needs).
class HeaderReader {
 public:
  HeaderReader(const std::string& text, const std::string& source) : s_(text), source_(source) {}

  MonitorHeader read() {
    MonitorHeader h;
    skip_space();
    expect('{');
    skip_space();
    if (peek() == '}') return h;
    for (;;) {
      skip_space();
      const std::string key = string_value();
      skip_space();
      expect(':');
      skip_space();
      if (key == "env_id") {
        if (peek() == '"') {
          h.env_id = string_value();
        } else if (!literal("null")) {
          fail("env_id is neither a string nor null");
        }
      } else if (key == "t_start") {
        if (literal("null")) {
          h.t_start.reset();
        } else {
          h.t_start = number_value("t_start");
        }
      } else {
        skip_value();
      }
      skip_space();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      expect('}');
      return h;
    }
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(source_ + ":1: the monitor header " + why +
                     " (expected #{\"t_start\": ..., \"env_id\": ...})");
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("is not a JSON object: '") + c + "' expected");
    ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  std::string string_value() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;
      out += s_[i_++];
    }
    expect('"');
    return out;
  }
  double number_value(const char* key) {
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail(std::string(key) + " is not a number");
    i_ += static_cast<std::size_t>(end - begin);
    return v;
  }
  void skip_value() {
    if (peek() == '"') {
      string_value();
      return;
    }
    int depth = 0;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '"') {
        string_value();
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if (c == '}' || c == ']') {
        if (depth == 0) return;
        --depth;
      }
      if (c == ',' && depth == 0) return;
      ++i_;
    }
  }

  const std::string& s_;
  const std::string& source_;
  std::size_t i_ = 0;
};

}  // namespace

MonitorHeader parse_monitor_header(const std::string& json, const std::string& source) {
  std::string text = json;
  while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return HeaderReader(text, source).read();
}

std::string without_utf8_bom(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  return text;
}

}  // namespace codelevel::results
