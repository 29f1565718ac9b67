#include "stats/data_file.h"

#include <filesystem>

#include "common/error.h"
#include "common/input_file.h"

namespace codelevel::stats::data_file {

void fail(const std::string& label, const toml::node* where, const std::string& msg) {
  std::string m = label + ": " + msg;
  if (where != nullptr && where->source().begin.line > 0) {
    m += " (line " + std::to_string(where->source().begin.line) + ")";
  }
  throw InputError(m);
}

toml::table parse(const std::string& label, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(label + ": not found or not a regular file");
  }
  const std::string text = read_input_file(path, label);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(label + ": malformed TOML at line " + std::to_string(e.source().begin.line) +
                     ": " + std::string(e.description()));
  }
}

const toml::node& need(const std::string& label, const toml::table& t, std::string_view key,
                       const std::string& where) {
  const toml::node* n = t.get(key);
  if (n == nullptr) fail(label, &t, "missing key '" + where + std::string(key) + "'");
  return *n;
}

const toml::table& need_table(const std::string& label, const toml::table& t, std::string_view key,
                              const std::string& where) {
  const toml::node& n = need(label, t, key, where);
  if (!n.is_table()) fail(label, &n, "'" + where + std::string(key) + "' is not a table");
  return *n.as_table();
}

std::string need_string(const std::string& label, const toml::table& t, std::string_view key,
                        const std::string& where) {
  const toml::node& n = need(label, t, key, where);
  if (!n.is_string()) fail(label, &n, "'" + where + std::string(key) + "' is not a string");
  return *n.value<std::string>();
}

double need_number(const std::string& label, const toml::table& t, std::string_view key,
                   const std::string& where) {
  const toml::node& n = need(label, t, key, where);
  if (!n.is_number()) fail(label, &n, "'" + where + std::string(key) + "' is not a number");
  return *n.value<double>();
}

std::vector<std::string> need_strings(const std::string& label, const toml::table& t,
                                      std::string_view key) {
  const toml::node& n = need(label, t, key, "");
  std::string name = "'";
  name.append(key).append("'");
  const toml::array* a = n.as_array();
  if (a == nullptr) fail(label, &n, name + " is not an array");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(label, &e, name + " holds a non-string");
    out.push_back(*e.value<std::string>());
  }
  if (out.empty()) fail(label, &n, name + " is empty");
  return out;
}

}  // namespace codelevel::stats::data_file
