#include "results/config_cell.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "common/error.h"
#include "common/rng.h"
#include "results/plain_text.h"

namespace codelevel::results {
namespace {

bool number_of(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno != ERANGE;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The node as --set text, for messages.
std::string node_text(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) return s->get();
  node.visit([&](const auto& n) { out << n; });
  return out.str();
}

std::string q(const std::string& text) { return "'" + escaped_text(text) + "'"; }

}  // namespace

RunConfig check_run_config(const std::string& text, const std::string& hash,
                           const std::string& source, const ConfigReader& reader) {
  char digest[20];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  if (hash != digest) {
    throw InputError(source + ": the configuration hashes to " + digest + ", not to its name " +
                     q(hash) + " (config_hash of its text)");
  }
  RunConfig c;
  c.text = text;
  try {
    c.table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line) +
                     ": malformed TOML: " + escaped_text(std::string(e.description())));
  }
  const auto* algo = c.table.get_as<std::string>("algo");
  const auto* env = c.table.get_as<std::string>("env");
  if (algo == nullptr || env == nullptr) {
    throw InputError(source + ": the configuration lacks algo or env (strings)");
  }
  c.algo = algo->get();
  c.env = env->get();
  if (reader) {
    ConfigReading read;
    try {
      read = reader(text, source);
      c.table = toml::parse(read.values, source);
    } catch (const InputError& e) {
      throw InputError(escaped_text(e.what()));
    } catch (const toml::parse_error& e) {
      throw InputError(source + ": the configuration layer's values are no TOML: " +
                       escaped_text(std::string(e.description())));
    }
    if (read.hash != hash) {
      throw InputError(source + ": the configuration it sets hashes to " + escaped_text(read.hash) +
                       ", not to its name " + q(hash) + " (its text is not the canonical form)");
    }
  }
  return c;
}

bool config_value_is(const toml::node& node, const std::string& text) {
  if (const auto* b = node.as_boolean()) {
    return b->get() ? text == "true" || text == "1" : text == "false" || text == "0";
  }
  if (node.is_number()) {
    double v = 0;
    const double have = node.is_integer() ? static_cast<double>(node.as_integer()->get())
                                          : node.as_floating_point()->get();
    return number_of(text, v) && v == have;
  }
  if (const auto* s = node.as_string()) return s->get() == text;
  if (const auto* a = node.as_array()) {
    std::string body = trimmed(text);
    if (body.size() >= 2 && body.front() == '[' && body.back() == ']') {
      body = body.substr(1, body.size() - 2);
    }
    std::vector<std::string> items;
    std::stringstream ss(body);
    for (std::string item; std::getline(ss, item, ',');) items.push_back(trimmed(item));
    if (items.size() != a->size()) return false;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!config_value_is(*a->get(i), items[i])) return false;
    }
    return true;
  }
  return false;
}

StudyCellFit::StudyCellFit(const Study& study, const std::vector<const RunConfig*>& configs)
    : study_(study), configs_(configs) {}

std::string StudyCellFit::value_mismatch(const RunConfig& config, const std::string& key,
                                         const std::string& value) const {
  if (const toml::node* node = config.table.get(key)) {
    if (config_value_is(*node, value)) return "";
    return "its configuration has " + key + " = " + q(node_text(*node)) + ", the cell " + q(value);
  }
  for (const RunConfig* other : configs_) {
    const toml::node* node = other->table.get(key);
    if (node != nullptr && config_value_is(*node, value)) {
      return "its configuration omits " + key + " (its default), which other runs of the study " +
             "set to " + q(value) + " explicitly";
    }
  }
  return "";
}

std::string StudyCellFit::mismatch(const RunConfig& config, const Cell& cell) const {
  if (config.algo != cell.algo) {
    return "its configuration has algo " + q(config.algo) + ", the cell " + q(cell.algo);
  }
  if (config.env != cell.env) {
    return "its configuration has env " + q(config.env) + ", the cell " + q(cell.env);
  }
  for (const auto& [key, value] : cell.grid) {
    if (std::string m = value_mismatch(config, key, value); !m.empty()) return m;
  }
  for (const std::string& kv : study_.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = kv.substr(0, eq);
    bool gridded = false;
    for (const auto& g : cell.grid) gridded = gridded || g.first == key;
    if (gridded) continue;
    if (std::string m = value_mismatch(config, key, kv.substr(eq + 1)); !m.empty()) {
      return m + " (the study's set)";
    }
  }
  const auto* iterations = config.table.get_as<std::int64_t>("iterations");
  const auto* per = config.table.get_as<std::int64_t>("steps_per_iteration");
  if (iterations != nullptr && per != nullptr && per->get() > 0 &&
      iterations->get() != study_.steps / per->get()) {
    return "its configuration has " + std::to_string(iterations->get()) +
           " iterations, the study's budget of " + std::to_string(study_.steps) + " steps gives " +
           std::to_string(study_.steps / per->get());
  }
  return "";
}

}  // namespace codelevel::results
