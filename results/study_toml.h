// Reading study TOML (results/study.cpp, results/study_design.cpp): errors that name the file and
// line, and scalars as --set text.
#pragma once

#include <string>

#include <toml++/toml.h>

namespace codelevel::results {

// Throws InputError "study <source>[:<line of where>]: <msg>".
[[noreturn]] void study_fail(const std::string& source, const toml::node* where,
                             const std::string& msg);

// A TOML scalar as --set text (strings unquoted, numbers in shortest round-trip form, booleans
// true/false); anything else fails with "<what> is not a string, number or boolean".
std::string study_scalar_text(const std::string& source, const toml::node& n,
                              const std::string& what);

}  // namespace codelevel::results
