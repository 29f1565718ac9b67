// `codelevel numerics verify`: the proof that this build computes the same bits as the build of
// an older numerics version, on runs stored by it (harness/numerics_verify.h); `--record` then
// records the two versions as equivalent (harness/numerics_record.h). `codelevel numerics
// override`: whether a configuration override acts on stored runs (harness/override_effect.h).
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "harness/numerics_record.h"
#include "harness/numerics_verify.h"
#include "harness/override_effect.h"
#include "results/store.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

// "a, b, c".
std::string join(const std::set<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

int numerics_verify(const Args& args) {
  po::options_description desc(
      "codelevel numerics verify: retrain the first iterations of stored runs of an older\n"
      "numerics version with this build and compare every stored value bit for bit (the store\n"
      "is only read); exit 0 if all are identical, 1 if any differs");
  harness::VerifyOptions o;
  std::string version, equivalences = numerics_equivalences_path();
  bool record = false;
  desc.add_options()("help,h", "show this help")("store", po::value(&o.store_path)->required(),
                                                 "result store (SQLite file)")(
      "iterations", po::value(&o.iterations)->default_value(3), "iterations K retrained per run")(
      "runs", po::value(&o.runs_per_pair)->default_value(2),
      "runs N per (numerics version, algo, env)")(
      "version", po::value(&version),
      "stored numerics version to verify (default: every stored version but this build's)")(
      "jobs", po::value(&o.jobs)->default_value(1), "worker threads")(
      "record", po::bool_switch(&record),
      "if all are identical, record this build's version as equivalent in the equivalence file")(
      "equivalences", po::value(&equivalences),
      "equivalence file --record appends to (default: reference/numerics-equivalences.toml)");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  if (vm.count("version")) o.version = version;
  if (vm.count("equivalences") && equivalences.empty()) {
    throw InputError("--equivalences must not be empty");
  }
  const harness::VerifyPlan plan = harness::plan_numerics_verify(o);
  const std::string raw = raw_numerics_version();
  std::string same_as;
  if (record) {
    std::set<std::string> canonical;
    const auto list = load_numerics_equivalences(equivalences);
    for (const auto& v : plan.versions) canonical.insert(canonical_numerics_version(v, list));
    if (canonical.size() > 1) {
      throw InputError("--record: store '" + o.store_path + "' holds runs of several numerics " +
                       "versions (" + join(canonical) + "); pass --version");
    }
    same_as = *canonical.begin();
    const std::string refusal = harness::equivalence_refusal(equivalences, raw, same_as);
    if (!refusal.empty()) throw InputError("--record: " + refusal);
  }
  std::set<std::string> algos, envs, versions(plan.versions.begin(), plan.versions.end());
  for (const auto& t : plan.runs) {
    algos.insert(t.algo);
    envs.insert(t.env);
  }
  std::printf(
      "numerics verify: store %s, this build computes %s; %zu run(s) of numerics version %s, "
      "%d iteration(s) each\n",
      o.store_path.c_str(), raw.c_str(), plan.runs.size(), join(versions).c_str(), o.iterations);
  std::fflush(stdout);
  const auto results =
      harness::verify_numerics(plan, o.iterations, o.jobs, [](const harness::VerifyResult& r) {
        const auto& t = r.target;
        if (!r.identical) {
          std::printf("%s #%d %s differs: %s\n", t.cell.c_str(), t.replicate, t.run_id.c_str(),
                      r.difference.c_str());
        } else if (r.not_stored > 0) {
          std::printf("%s #%d %s identical (%lld values; %lld not stored)\n", t.cell.c_str(),
                      t.replicate, t.run_id.c_str(), static_cast<long long>(r.compared),
                      static_cast<long long>(r.not_stored));
        } else {
          std::printf("%s #%d %s identical (%lld values)\n", t.cell.c_str(), t.replicate,
                      t.run_id.c_str(), static_cast<long long>(r.compared));
        }
        std::fflush(stdout);
      });
  int identical = 0;
  long long compared = 0, not_stored = 0;
  for (const auto& r : results) {
    identical += r.identical ? 1 : 0;
    compared += r.compared;
    not_stored += r.not_stored;
  }
  const int differing = static_cast<int>(results.size()) - identical;
  const std::string differ =
      differing == 0 ? ""
                     : ", " + std::to_string(differing) + (differing == 1 ? " differs" : " differ");
  const std::string values = std::to_string(compared) + " stored values compared, " +
                             std::to_string(not_stored) + " recomputed values not stored";
  std::printf(
      "summary: %d of %zu run(s) identical bit for bit over %d iteration(s) (numerics version %s; "
      "algos %s; envs %s; %s)%s\n",
      identical, results.size(), o.iterations, join(versions).c_str(), join(algos).c_str(),
      join(envs).c_str(), values.c_str(), differ.c_str());
  if (differing > 0) {
    if (record) std::printf("not recorded: %d run(s) differ\n", differing);
    return 1;
  }
  if (record) {
    NumericsEquivalence e;
    e.version = raw;
    e.same_as = same_as;
    e.proof = "codelevel numerics verify --iterations " + std::to_string(o.iterations) +
              " --runs " + std::to_string(o.runs_per_pair) + ": " + std::to_string(results.size()) +
              " runs of version " + same_as + " in store '" + o.store_path +
              "' identical bit for bit over " + std::to_string(o.iterations) +
              " iterations (algos " + join(algos) + "; envs " + join(envs) + "; " + values + "), " +
              results::utc_now();
    e = harness::record_numerics_equivalence(equivalences, e);
    std::printf("recorded in %s: version = %s, same_as = %s\n", equivalences.c_str(),
                e.version.c_str(), e.same_as.c_str());
  }
  return 0;
}

// "a, b" of a list.
std::string join(const std::vector<std::string>& items) {
  return join(std::set<std::string>(items.begin(), items.end()));
}

int numerics_override(const Args& args) {
  po::options_description desc(
      "codelevel numerics override: retrain stored runs of this build's numerics version with\n"
      "configuration overrides (same seed) and compare their first K iterations bit for bit\n"
      "with the stored rows: a run that comes out identical shows the overrides never acted on\n"
      "it over those iterations (the store is only read); exit 0 if no run changed, 1 if any did");
  harness::OverrideOptions o;
  int iterations = 0;
  desc.add_options()("help,h", "show this help")("store", po::value(&o.store_path)->required(),
                                                 "result store (SQLite file)")(
      "set", po::value(&o.overrides)->composing(),
      "key=value applied to each run's stored configuration (repeatable)")(
      "where", po::value(&o.where)->composing(),
      "only runs whose configuration has key=value (repeatable; e.g. algo=ppo)")(
      "runs", po::value(&o.runs_per_pair)->default_value(2), "runs N per (algo, env)")(
      "iterations", po::value(&iterations),
      "iterations K compared per run (default: the fewest stored among the chosen runs)")(
      "jobs", po::value(&o.jobs)->default_value(1), "worker threads");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  if (vm.count("iterations")) o.iterations = iterations;
  const harness::OverridePlan plan = harness::plan_override_effect(o);
  const std::string overrides = join(o.overrides);
  const std::string filter = o.where.empty() ? "" : " with " + join(o.where);
  std::printf(
      "numerics override: store %s; %s on %zu of the %d run(s) of numerics version %s%s that it "
      "changes, %d iteration(s) each\n",
      o.store_path.c_str(), overrides.c_str(), plan.runs.size(), plan.matching,
      plan.version.c_str(), filter.c_str(), plan.iterations);
  std::fflush(stdout);
  harness::VerifyPlan runs;
  runs.runs = plan.runs;
  const auto results =
      harness::verify_numerics(runs, plan.iterations, o.jobs, [](const harness::VerifyResult& r) {
        const auto& t = r.target;
        if (r.identical) {
          std::printf("%s #%d %s unchanged (%lld values identical)\n", t.cell.c_str(), t.replicate,
                      t.run_id.c_str(), static_cast<long long>(r.compared));
        } else {
          std::printf("%s #%d %s changed: %s\n", t.cell.c_str(), t.replicate, t.run_id.c_str(),
                      r.difference.c_str());
        }
        std::fflush(stdout);
      });
  std::set<std::string> algos, envs;
  int changed = 0;
  for (const auto& r : results) {
    algos.insert(r.target.algo);
    envs.insert(r.target.env);
    changed += r.identical ? 0 : 1;
  }
  std::printf("summary: %s changed %d of %zu run(s) over %d iteration(s) (algos %s; envs %s)%s\n",
              overrides.c_str(), changed, results.size(), plan.iterations, join(algos).c_str(),
              join(envs).c_str(), changed == 0 ? ": it never acted on them" : "");
  return changed == 0 ? 0 : 1;
}

}  // namespace

int run_numerics(const Args& args) {
  const std::string usage =
      "usage: codelevel numerics verify --store S [--iterations K] [--runs N] [--version V]\n"
      "                                 [--jobs J] [--record] [--equivalences FILE]\n"
      "       codelevel numerics override --store S --set KEY=VALUE... [--where KEY=VALUE...]\n"
      "                                   [--runs N] [--iterations K] [--jobs J]\n\n"
      "subcommands:\n"
      "  verify   retrain the first K iterations of stored runs of an older numerics version\n"
      "           and compare them bit for bit; --record then records the versions as\n"
      "           equivalent (codelevel numerics verify --help)\n"
      "  override retrain stored runs of this build with configuration overrides and say\n"
      "           whether they changed any bit (codelevel numerics override --help)\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "verify") return numerics_verify(Args(args.begin() + 1, args.end()));
  if (args[0] == "override") return numerics_override(Args(args.begin() + 1, args.end()));
  throw InputError("unknown numerics subcommand '" + args[0] + "' (verify, override)");
}

}  // namespace codelevel::cli
