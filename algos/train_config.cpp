#include "algos/train_config.h"

#include <toml++/toml.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
#include <variant>

#include "common/data_path.h"
#include "common/error.h"
#include "common/rng.h"
#include "envs/task.h"

namespace codelevel {
namespace {

using FieldRef =
    std::variant<bool*, int*, double*, std::string*, std::vector<int>*, PolicyStep*, KlSchedule*,
                 OptimizerKind*, RewardScalingMode*, InitScheme*, Activation*>;

// A late key was added after stored runs existed: the canonical form omits it while it holds its
// default, and a canonical text without it reads as the default, so adding it changes no stored
// configuration's hash, seed or run id.
struct Field {
  const char* key;
  std::function<FieldRef(TrainConfig&)> ref;
  bool late = false;
};

#define CL_FIELD(name, expr)                                   \
  Field {                                                      \
    name, [](TrainConfig& c) -> FieldRef { return &(c.expr); } \
  }
#define CL_LATE_FIELD(name, expr)                                    \
  Field {                                                            \
    name, [](TrainConfig& c) -> FieldRef { return &(c.expr); }, true \
  }

// Every configurable key, in canonical (printing and hashing) order.
const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      CL_FIELD("algo", algo),
      CL_FIELD("env", env),
      CL_FIELD("step", step),
      CL_FIELD("iterations", iterations),
      CL_FIELD("steps_per_iteration", steps_per_iteration),
      CL_FIELD("gamma", gamma),
      CL_FIELD("lambda", lambda),
      CL_FIELD("hidden_sizes", hidden_sizes),
      CL_FIELD("value_clipping", opt.value_clipping),
      CL_FIELD("value_clip_eps", opt.value_clip_eps),
      CL_FIELD("reward_scaling", opt.reward_scaling),
      CL_FIELD("initialization", opt.initialization),
      CL_FIELD("lr_annealing", opt.lr_annealing),
      CL_FIELD("reward_clipping", opt.reward_clipping),
      CL_FIELD("observation_normalization", opt.observation_normalization),
      CL_FIELD("observation_clipping", opt.observation_clipping),
      CL_FIELD("activation", opt.activation),
      CL_FIELD("gradient_clipping", opt.gradient_clipping),
      CL_FIELD("ppo_epochs", ppo_epochs),
      CL_FIELD("num_minibatches", num_minibatches),
      CL_FIELD("clip_eps", clip_eps),
      CL_FIELD("entropy_coeff", entropy_coeff),
      CL_FIELD("policy_optimizer", policy_optimizer),
      CL_FIELD("policy_lr", policy_lr),
      CL_FIELD("adam_eps", adam_eps),
      CL_FIELD("value_lr", value_lr),
      CL_FIELD("value_epochs", value_epochs),
      CL_FIELD("max_kl", max_kl),
      CL_FIELD("max_kl_final", max_kl_final),
      CL_FIELD("kl_schedule", kl_schedule),
      CL_FIELD("fisher_fraction", fisher_fraction),
      CL_FIELD("cg_iterations", cg_iterations),
      CL_FIELD("cg_damping", cg_damping),
      CL_FIELD("max_backtracks", max_backtracks),
      CL_FIELD("reward_return_reset", reward_return_reset),
      CL_FIELD("welford_first_sample_quirk", welford_first_sample_quirk),
      CL_FIELD("push_terminal_observation", push_terminal_observation),
      CL_FIELD("diagnostics_every", diagnostics_every),
      CL_LATE_FIELD("sigma_as_variance", sigma_as_variance),
      CL_LATE_FIELD("value_clip_signed_max", value_clip_signed_max),
  };
  return table;
}
#undef CL_FIELD
#undef CL_LATE_FIELD

const Field* find_field(const std::string& key) {
  for (const auto& f : fields()) {
    if (key == f.key) return &f;
  }
  return nullptr;
}

// `key` in lower case with '-' read as '_', for matching a mistyped key.
std::string folded_key(const std::string& key) {
  std::string out;
  for (char ch : key) {
    const unsigned char u = static_cast<unsigned char>(ch);
    out += ch == '-' ? '_' : static_cast<char>(std::tolower(u));
  }
  return out;
}

// `key` folded and without its underscores ("valueclipping", "Value-Clipping").
std::string squeezed_key(const std::string& key) {
  std::string out;
  for (char ch : folded_key(key))
    if (ch != '_') out += ch;
  return out;
}

// Levenshtein distance of two short strings.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The keys `key` may have meant: the one it spells apart from case, '-' and '_' if any; else
// those within an edit distance of max(1, length / 4) of it, nearest first; else those sharing
// its first word.
std::vector<std::string> near_keys(const std::string& key) {
  for (const auto& f : fields()) {
    if (squeezed_key(f.key) == squeezed_key(key)) return {f.key};
  }
  const std::string folded = folded_key(key);
  const std::size_t reach = std::max<std::size_t>(1, folded.size() / 4);
  std::vector<std::pair<std::size_t, std::string>> close;
  for (const auto& f : fields()) {
    const std::size_t d = edit_distance(folded, f.key);
    if (d <= reach) close.emplace_back(d, f.key);
  }
  std::stable_sort(close.begin(), close.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (const auto& [d, k] : close) out.push_back(k);
  if (!out.empty()) return out;
  const std::string head = folded.substr(0, folded.find('_'));
  for (const auto& f : fields()) {
    if (std::string(f.key).rfind(head, 0) == 0) out.push_back(f.key);
  }
  return out;
}

// The most weights either network may have: a guard against a width typed with extra digits
// (the paper's networks have about 10^4; 2^24 float32 weights are 64 MB, held some ten times over
// by the two networks' parameters, gradients and Adam moments). Counted with kBoundInputs inputs
// and kBoundOutputs outputs, so the bound is the same for every task.
constexpr double kMaxNetworkWeights = 16777216.0;
constexpr double kBoundInputs = 376;  // the largest observation of any task (Humanoid-v2)
constexpr double kBoundOutputs = 17;  // the largest action of any task (Humanoid-v2)

// The weights of a network with `hidden` widths between kBoundInputs and kBoundOutputs.
double network_weight_bound(const std::vector<int>& hidden) {
  double w = 0.0;
  double in = kBoundInputs;
  for (int h : hidden) {
    w += in * h;
    in = h;
  }
  return w + in * kBoundOutputs;
}

// Why hidden_sizes giving `weights` weights is refused.
std::string fmt_weights(double weights) {
  char buf[160];
  std::snprintf(buf, sizeof(buf),
                "gives a network of about %.3g weights (with %g inputs); the limit is %.0f",
                weights, kBoundInputs, kMaxNetworkWeights);
  return buf;
}

std::string known_keys_hint(const std::string& key) {
  std::string hint;
  for (const std::string& k : near_keys(key)) hint += (hint.empty() ? "" : ", ") + k;
  return hint.empty() ? " (codelevel config show lists every key)"
                      : " (did you mean " + hint + "?)";
}

std::string type_name(const FieldRef& r) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
        if constexpr (std::is_same_v<T, int>) return "an integer";
        if constexpr (std::is_same_v<T, double>) return "a number";
        if constexpr (std::is_same_v<T, std::string>) return "a string";
        if constexpr (ConfigOption<T>) return option_choices<T>();
        return "a list of integers";
      },
      r);
}

// Sets a field from a TOML node; returns false on a type mismatch.
bool set_from_toml(const FieldRef& r, const toml::node& node) {
  return std::visit(
      [&](auto* p) -> bool {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (!node.is_boolean()) return false;
          *p = node.as_boolean()->get();
        } else if constexpr (std::is_same_v<T, int>) {
          if (!node.is_integer()) return false;
          *p = static_cast<int>(node.as_integer()->get());
        } else if constexpr (std::is_same_v<T, double>) {
          if (node.is_integer()) {
            *p = static_cast<double>(node.as_integer()->get());
          } else if (node.is_floating_point()) {
            *p = node.as_floating_point()->get();
          } else {
            return false;
          }
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (!node.is_string()) return false;
          *p = node.as_string()->get();
        } else if constexpr (ConfigOption<T>) {
          if (!node.is_string()) return false;
          return try_parse_option(node.as_string()->get(), *p);
        } else {
          const toml::array* arr = node.as_array();
          if (arr == nullptr) return false;
          std::vector<int> v;
          for (const auto& e : *arr) {
            if (!e.is_integer()) return false;
            v.push_back(static_cast<int>(e.as_integer()->get()));
          }
          *p = v;
        }
        return true;
      },
      r);
}

bool parse_int(const std::string& s, int& out) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno != 0 || v < INT32_MIN || v > INT32_MAX) return false;
  out = static_cast<int>(v);
  return true;
}

// Sets a field from command-line text; returns false if the text does not parse.
bool set_from_text(const FieldRef& r, const std::string& text) {
  return std::visit(
      [&](auto* p) -> bool {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (text == "true" || text == "1") {
            *p = true;
          } else if (text == "false" || text == "0") {
            *p = false;
          } else {
            return false;
          }
        } else if constexpr (std::is_same_v<T, int>) {
          return parse_int(text, *p);
        } else if constexpr (std::is_same_v<T, double>) {
          // Decimal only: std::strtod would also read hex ("0x10" as 16) and leading blanks.
          const char* first = text.data() + (text.starts_with('+') ? 1 : 0);
          const char* last = text.data() + text.size();
          double v = 0.0;
          const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
          if (first == last || ec != std::errc{} || end != last || !std::isfinite(v)) return false;
          *p = v;
        } else if constexpr (std::is_same_v<T, std::string>) {
          *p = text;
        } else if constexpr (ConfigOption<T>) {
          return try_parse_option(text, *p);
        } else {
          std::string body = text;
          if (!body.empty() && body.front() == '[' && body.back() == ']') {
            body = body.substr(1, body.size() - 2);
          }
          std::vector<int> v;
          std::stringstream ss(body);
          std::string item;
          while (std::getline(ss, item, ',')) {
            int x = 0;
            if (!parse_int(item, x)) return false;
            v.push_back(x);
          }
          *p = v;
        }
        return true;
      },
      r);
}

std::string format_value(const FieldRef& r) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) return *p ? "true" : "false";
        if constexpr (std::is_same_v<T, int>) return std::to_string(*p);
        if constexpr (std::is_same_v<T, double>) {
          char buf[40];
          for (int digits = 15; digits <= 17; ++digits) {  // shortest text that round-trips
            std::snprintf(buf, sizeof(buf), "%.*g", digits, *p);
            if (std::strtod(buf, nullptr) == *p) break;
          }
          std::string s = buf;
          if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
          return s;
        }
        if constexpr (std::is_same_v<T, std::string>) return "\"" + *p + "\"";
        if constexpr (ConfigOption<T>) return "\"" + std::string(option_name(*p)) + "\"";
        if constexpr (std::is_same_v<T, std::vector<int>>) {
          std::string s = "[";
          for (std::size_t i = 0; i < p->size(); ++i)
            s += (i ? ", " : "") + std::to_string((*p)[i]);
          return s + "]";
        }
      },
      r);
}

// ", got '<text>'" for a string node (naming a rejected option value), else "".
std::string got_text(const toml::node& node) {
  if (!node.is_string()) return "";
  return ", got '" + std::string(node.as_string()->get()) + "'";
}

// Applies the keys of one TOML table (sub-tables skipped) with errors naming file and line.
void apply_table(TrainConfig& c, const toml::table& table, const std::string& file) {
  for (const auto& [k, node] : table) {
    if (node.is_table()) continue;
    const std::string key(k.str());
    const std::string where = file + ":" + std::to_string(node.source().begin.line);
    if (key == "algo" || key == "env") {
      throw InputError(where + ": '" + key + "' cannot be set in a preset");
    }
    const Field* f = find_field(key);
    if (f == nullptr)
      throw InputError(where + ": unknown config key '" + key + "'" + known_keys_hint(key));
    FieldRef r = f->ref(c);
    if (!set_from_toml(r, node)) {
      throw InputError(where + ": config key '" + key + "' must be " + type_name(r) +
                       got_text(node));
    }
  }
}

toml::table parse_toml_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError("cannot read '" + path + "'");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) +
                     ": malformed TOML: " + std::string(e.description()));
  }
}

std::string env_family(const std::string& env) { return env.substr(0, env.find('-')); }

}  // namespace

std::vector<std::string> preset_names() {
  return {"ppo", "ppo-m", "ppo-noclip", "trpo", "trpo-plus"};
}

void TrainConfig::validate() const {
  auto bad = [](const std::string& key, const std::string& why) {
    throw InputError("config key '" + key + "' " + why);
  };
  const auto ids = task_ids();
  if (std::find(ids.begin(), ids.end(), env) == ids.end()) make_task(env);  // names the id
  if (iterations < 1) bad("iterations", "must be >= 1");
  if (num_minibatches < 1) bad("num_minibatches", "must be >= 1");
  if (steps_per_iteration < 2 * num_minibatches) {
    bad("steps_per_iteration", "must be >= 2 * num_minibatches (each minibatch needs 2 samples)");
  }
  if (!(gamma >= 0 && gamma <= 1)) bad("gamma", "must be in [0, 1]");
  if (!(lambda >= 0 && lambda <= 1)) bad("lambda", "must be in [0, 1]");
  if (hidden_sizes.empty()) bad("hidden_sizes", "must list at least one layer");
  for (int h : hidden_sizes) {
    if (h < 1) bad("hidden_sizes", "entries must be >= 1");
  }
  if (const double w = network_weight_bound(hidden_sizes); w > kMaxNetworkWeights) {
    bad("hidden_sizes", fmt_weights(w));
  }
  if (!(policy_lr > 0)) bad("policy_lr", "must be > 0");
  if (!(value_lr > 0)) bad("value_lr", "must be > 0");
  if (!(adam_eps > 0)) bad("adam_eps", "must be > 0");
  if (!(clip_eps > 0)) bad("clip_eps", "must be > 0");
  if (!(opt.value_clip_eps > 0)) bad("value_clip_eps", "must be > 0");
  if (ppo_epochs < 0 || value_epochs < 0)
    bad(ppo_epochs < 0 ? "ppo_epochs" : "value_epochs", "must be >= 0");
  if (!(max_kl > 0)) bad("max_kl", "must be > 0");
  if (!(max_kl_final > 0)) bad("max_kl_final", "must be > 0");
  if (!(fisher_fraction > 0 && fisher_fraction <= 1)) bad("fisher_fraction", "must be in (0, 1]");
  if (static_cast<int>(fisher_fraction * steps_per_iteration) < 1) {
    bad("fisher_fraction", "selects no state at this steps_per_iteration");
  }
  if (cg_iterations < 1) bad("cg_iterations", "must be >= 1");
  if (!(cg_damping >= 0)) bad("cg_damping", "must be >= 0");
  if (max_backtracks < 1) bad("max_backtracks", "must be >= 1");
  if (diagnostics_every < 0) bad("diagnostics_every", "must be >= 0");
}

void apply_override(TrainConfig& config, const std::string& key_value) {
  const auto eq = key_value.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set expects key=value, got '" + key_value + "'");
  }
  const std::string key = key_value.substr(0, eq);
  const std::string value = key_value.substr(eq + 1);
  const Field* f = find_field(key);
  if (f == nullptr) throw InputError("unknown config key '" + key + "'" + known_keys_hint(key));
  if (key == "algo" || key == "env") {
    throw InputError("'" + key + "' is chosen with --" + key + ", not --set");
  }
  FieldRef r = f->ref(config);
  if (!set_from_text(r, value)) {
    throw InputError("config key '" + key + "' must be " + type_name(r) + ", got '" + value + "'");
  }
}

TrainConfig resolve_config(const std::string& algo, const std::string& env,
                           const std::vector<std::string>& overrides) {
  const auto names = preset_names();
  if (std::find(names.begin(), names.end(), algo) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown algorithm '" + algo + "' (known: " + known + ")");
  }
  make_task(env);  // throws on an unknown env id
  TrainConfig c;
  c.algo = algo;
  c.env = env;
  const std::string base = data_path("reference/presets/base.toml");
  apply_table(c, parse_toml_file(base), base);
  const std::string preset = data_path("reference/presets/" + algo + ".toml");
  const toml::table t = parse_toml_file(preset);
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (key != "all" && key != "env") {
      throw InputError(preset + ":" + std::to_string(node.source().begin.line) +
                       ": unexpected top-level key '" + key + "' (expected [all] and [env.*])");
    }
  }
  if (const toml::table* all = t["all"].as_table()) apply_table(c, *all, preset);
  if (const toml::table* e = t["env"][env_family(env)].as_table()) apply_table(c, *e, preset);
  for (const auto& kv : overrides) apply_override(c, kv);
  c.validate();
  return c;
}

TrainConfig parse_config_toml(const std::string& text, const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line) +
                     ": malformed TOML: " + std::string(e.description()));
  }
  TrainConfig c;
  for (const auto& f : fields()) {
    const toml::node* node = t.get(f.key);
    if (node == nullptr && f.late) continue;  // omitted at its default
    if (node == nullptr) throw InputError(source + ": configuration lacks key '" + f.key + "'");
    FieldRef r = f.ref(c);
    if (!set_from_toml(r, *node)) {
      throw InputError(source + ":" + std::to_string(node->source().begin.line) + ": config key '" +
                       f.key + "' must be " + type_name(r) + got_text(*node));
    }
  }
  for (const auto& [k, node] : t) {
    if (find_field(std::string(k.str())) == nullptr) {
      throw InputError(source + ":" + std::to_string(node.source().begin.line) +
                       ": unknown config key '" + std::string(k.str()) + "'");
    }
  }
  c.validate();
  return c;
}

namespace {

// "key = value" lines, in canonical order, of the keys of the canonical form (late_defaults =
// false) or of the late keys it omits because they hold their defaults (true).
std::string field_lines(const TrainConfig& config, bool late_defaults) {
  TrainConfig copy = config;
  TrainConfig defaults;
  std::string out;
  for (const auto& f : fields()) {
    const std::string value = format_value(f.ref(copy));
    const bool late_default = f.late && value == format_value(f.ref(defaults));
    if (late_default == late_defaults) out += std::string(f.key) + " = " + value + "\n";
  }
  return out;
}

}  // namespace

std::string to_toml(const TrainConfig& config) { return field_lines(config, false); }

std::string late_keys_at_default(const TrainConfig& config) { return field_lines(config, true); }

std::string config_hash(const TrainConfig& config) {
  char buf[20];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(fnv1a64(to_toml(config))));
  return buf;
}

}  // namespace codelevel
