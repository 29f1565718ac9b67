#include "results/results_names.h"

#include <cctype>

namespace codelevel::results {
namespace {

bool hex_digit(char c, bool lowercase_only) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') ||
         (!lowercase_only && c >= 'A' && c <= 'F');
}

bool name_char(char c, const char* punctuation) {
  if (std::isalnum(static_cast<unsigned char>(c))) return true;
  for (const char* p = punctuation; *p != '\0'; ++p) {
    if (c == *p) return true;
  }
  return false;
}

}  // namespace

bool is_config_hash(const std::string& text) {
  if (text.size() != 16) return false;
  for (char c : text) {
    if (!hex_digit(c, true)) return false;
  }
  return true;
}

bool is_study_name(const std::string& text) {
  if (text.empty() || text.front() == '.') return false;
  for (char c : text) {
    if (!name_char(c, "-_.")) return false;
  }
  return true;
}

bool is_numerics_version_name(const std::string& text) {
  if (text.empty() || text.rfind("foreign", 0) == 0) return false;
  for (char c : text) {
    if (!name_char(c, "+-_.")) return false;
  }
  return true;
}

bool has_our_run_id_shape(const std::string& run_id) {
  if (run_id.size() < 19 || run_id[16] != '-') return false;
  for (std::size_t i = 0; i < 16; ++i) {
    if (!hex_digit(run_id[i], false)) return false;
  }
  std::size_t i = 17;
  while (i < run_id.size() && std::isdigit(static_cast<unsigned char>(run_id[i]))) ++i;
  return i > 17 && i < run_id.size() && run_id[i] == '-';
}

}  // namespace codelevel::results
