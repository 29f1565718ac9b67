#include "results/plain_text.h"

#include <cstdint>
#include <cstdio>

#include "common/utf8.h"

namespace codelevel::results {
namespace {

bool control(std::uint32_t code) { return code < 0x20 || (code >= 0x7F && code <= 0x9F); }

}  // namespace

std::string plain_text_problem(const std::string& text, bool lines) {
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t code = 0;
    const std::size_t n = utf8_sequence(text, i, code);
    if (n == 0) return "is not UTF-8 at byte " + std::to_string(i);
    if (control(code) && !(lines && (code == '\n' || code == '\t'))) {
      return "holds the control character " + escaped_text(text.substr(i, n)) + " at byte " +
             std::to_string(i);
    }
    i += n;
  }
  return "";
}

std::string escaped_text(const std::string& text) {
  std::string out;
  char buf[16];
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t code = 0;
    const std::size_t n = utf8_sequence(text, i, code);
    if (n == 0) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(text[i]));
      out += buf;
      ++i;
      continue;
    }
    if (code == '\n') {
      out += "\\n";
    } else if (code == '\r') {
      out += "\\r";
    } else if (code == '\t') {
      out += "\\t";
    } else if (code == '\\') {
      out += "\\\\";
    } else if (control(code)) {
      std::snprintf(buf, sizeof buf, code < 0x80 ? "\\x%02x" : "\\u%04x", code);
      out += buf;
    } else {
      out.append(text, i, n);
    }
    i += n;
  }
  return out;
}

}  // namespace codelevel::results
