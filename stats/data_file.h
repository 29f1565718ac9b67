// Typed reads of the keys of a reference data file in TOML (the paper's tables, its
// hyperparameters, other implementations' published numbers). Every failure is an InputError
// "<label>: <message> (line N)", the label naming the kind of file and its path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace codelevel::stats::data_file {

// Throws InputError "<label>: <msg>", with " (line N)" if `where` has a source line.
[[noreturn]] void fail(const std::string& label, const toml::node* where, const std::string& msg);

// Parses the file at `path`; a missing file or malformed TOML is an InputError under `label`.
toml::table parse(const std::string& label, const std::string& path);

// t[key], which must exist; `where` prefixes the key in the message ("results.ppo.").
const toml::node& need(const std::string& label, const toml::table& t, std::string_view key,
                       const std::string& where);

// t[key] as a table.
const toml::table& need_table(const std::string& label, const toml::table& t, std::string_view key,
                              const std::string& where);

// t[key] as a string.
std::string need_string(const std::string& label, const toml::table& t, std::string_view key,
                        const std::string& where = "");

// t[key] as a number (integer or float).
double need_number(const std::string& label, const toml::table& t, std::string_view key,
                   const std::string& where = "");

// t[key] as a non-empty array of strings.
std::vector<std::string> need_strings(const std::string& label, const toml::table& t,
                                      std::string_view key);

}  // namespace codelevel::stats::data_file
