// `codelevel numerics verify`: a store swept by this build verifies identical; a tampered stored
// value is reported (field, iteration, both values) with exit 1; --record writes a correct
// equivalence entry for runs of another stored version and refuses when anything differs or the
// version is already listed; bad input is a one-line error with exit 2; the store is only read
// (the comparison of every stored table: tests/harness/numerics_verify_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../harness/numerics_verify_fixture.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "harness/numerics_verify.h"
#include "results/results_export.h"
#include "results/results_import.h"
#include "results/store.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::codelevel;
using testing::NumericsVerify;
using testing::read_file;

constexpr const char* kOld = "old0000+float32";

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST_F(NumericsVerify, SweptStoreVerifiesIdenticalAndIsOnlyRead) {
  const std::string store = copy("a.db");
  const std::string before = read_file(store);
  const VerifyPlan plan = plan_numerics_verify(options(store, numerics_version()));
  ASSERT_EQ(plan.runs.size(), 8u);  // 2 per (algo, env), every pair covered
  EXPECT_EQ(plan.versions, std::vector<std::string>{numerics_version()});
  EXPECT_EQ(plan.runs[0].cell, "ppo/Hopper-v2");
  EXPECT_EQ(plan.runs[0].replicate, 0);
  EXPECT_EQ(plan.runs[1].replicate, 1);
  EXPECT_EQ(plan.runs[7].cell, "trpo/Walker2d-v2");
  EXPECT_FALSE(plan.runs[0].stored.episodes.rows.empty());
  EXPECT_FALSE(plan.runs[0].stored.diagnostics.rows.empty());
  EXPECT_EQ(plan.runs[0].stored.iterations.rows.size(), 3u);
  int reported = 0;
  const auto results = verify_numerics(plan, 3, 2, [&](const VerifyResult& r) {
    EXPECT_EQ(r.target.run_id, plan.runs[static_cast<std::size_t>(reported++)].run_id);  // in order
  });
  EXPECT_EQ(reported, 8);
  for (const auto& r : results) EXPECT_TRUE(r.identical) << r.target.run_id << ": " << r.difference;

  VerifyOptions one = options(store, numerics_version());
  one.runs_per_pair = 1;
  one.iterations = 2;
  const VerifyPlan small = plan_numerics_verify(one);
  ASSERT_EQ(small.runs.size(), 4u);
  for (const auto& t : small.runs) EXPECT_EQ(t.replicate, 0) << t.cell;

  const auto r = codelevel("numerics verify --store '" + store + "' --version '" +
                           numerics_version() + "' --jobs 2");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("summary: 8 of 8 run(s) identical bit for bit over 3 iteration(s)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("trpo/Walker2d-v2 #1 " + run_of(store, "trpo/Walker2d-v2", 1) + " identical ("),
      std::string::npos)
      << r.out;
  EXPECT_EQ(read_file(store), before);  // not a byte written
}

TEST_F(NumericsVerify, TamperedValueIsReportedWithBothValues) {
  const std::string probe = copy("probe.db");
  const std::string id = run_of(probe, "trpo/Hopper-v2", 1);
  const std::string store =
      copy("t.db", "UPDATE iterations SET mean_return = mean_return + 1e-12 WHERE run_id = '" + id +
                       "' AND iteration = 1");
  const VerifyPlan plan = plan_numerics_verify(options(store, numerics_version()));
  const auto results = verify_numerics(plan, 3, 2, nullptr);
  int differing = 0;
  for (const auto& r : results) {
    if (r.target.run_id != id) {
      EXPECT_TRUE(r.identical) << r.difference;
      continue;
    }
    ++differing;
    EXPECT_FALSE(r.identical);
    EXPECT_EQ(r.difference.rfind("iteration 1: iterations.mean_return stored 0x", 0), 0u)
        << r.difference;
    EXPECT_NE(r.difference.find(", recomputed 0x"), std::string::npos) << r.difference;
  }
  EXPECT_EQ(differing, 1);

  const auto cli =
      codelevel("numerics verify --store '" + store + "' --version '" + numerics_version() + "'");
  EXPECT_EQ(cli.status, 1) << cli.out;
  EXPECT_NE(cli.out.find("trpo/Hopper-v2 #1 " + id +
                         " differs: iteration 1: "
                         "iterations.mean_return stored 0x"),
            std::string::npos)
      << cli.out;
  EXPECT_NE(cli.out.find("summary: 7 of 8 run(s) identical"), std::string::npos) << cli.out;
  EXPECT_NE(cli.out.find("1 differs"), std::string::npos) << cli.out;
}

TEST_F(NumericsVerify, ValuesAStoreDoesNotHoldAreCountedNotCompared) {
  const std::string probe = copy("probe.db");
  const std::string id = run_of(probe, "trpo/Hopper-v2", 0);
  const std::string run = "run_id = '" + id + "'";
  // As `codelevel import` leaves a run: no losses etc., only the last episodes.
  const std::string imported_like =
      "UPDATE iterations SET policy_loss = NULL, value_loss = NULL, entropy = NULL, mean_std = "
      "NULL, policy_lr = NULL, value_lr = NULL, kl_bound = NULL, trpo_accepted_step = NULL WHERE " +
      run + "; DELETE FROM episodes WHERE idx < 5 AND " + run;
  auto result = [&](const std::string& store) {
    VerifyOptions o = options(store, numerics_version());
    o.runs_per_pair = 1;
    for (const auto& r : verify_numerics(plan_numerics_verify(o), 3, 1, nullptr)) {
      if (r.target.run_id == id) return r;
    }
    return VerifyResult{};
  };
  const VerifyResult full = result(copy("full.db"));
  const VerifyResult partial = result(copy("partial.db", imported_like));
  EXPECT_TRUE(partial.identical) << partial.difference;
  EXPECT_EQ(partial.not_stored, 3 * 8 + 5 * 5);
  EXPECT_EQ(partial.compared + partial.not_stored, full.compared);
  const VerifyResult tampered = result(copy(
      "partial-tampered.db",
      imported_like + "; UPDATE episodes SET truncated = 1 - truncated WHERE idx = 5 AND " + run));
  EXPECT_FALSE(tampered.identical);
  EXPECT_NE(tampered.difference.find("episodes[idx=5].truncated stored "), std::string::npos)
      << tampered.difference;

  // A real export and import: identical, with the unexported values not stored.
  const std::string exported = tmp_ / "exported";
  export_results(copy("source.db"), {"tiny"}, exported);
  const std::string store = tmp_ / "imported.db";
  import_results(exported, store);
  const auto r =
      codelevel("numerics verify --store '" + store + "' --version '" + numerics_version() + "'");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("not stored)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("summary: 8 of 8 run(s) identical"), std::string::npos) << r.out;
}

TEST_F(NumericsVerify, RecordWritesAnEquivalenceOnlyWhenEverythingIsIdentical) {
  const std::string store =
      copy("old.db", std::string("UPDATE runs SET numerics_version = '") + kOld + "'");
  const std::string eq = tmp_ / "equivalences.toml";
  const std::string before = read_file(store);
  // Without --version: every stored version other than this build's, i.e. the old one.
  const auto r = codelevel("numerics verify --store '" + store + "' --record --equivalences '" +
                           eq + "' --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("8 run(s) of numerics version old0000+float32"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("recorded in " + eq), std::string::npos) << r.out;
  EXPECT_EQ(read_file(store), before);
  const auto list = load_numerics_equivalences(eq);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].version, raw_numerics_version());
  EXPECT_EQ(list[0].same_as, kOld);
  EXPECT_EQ(canonical_numerics_version(raw_numerics_version(), list), kOld);
  for (const char* part :
       {"codelevel numerics verify --iterations 3 --runs 2", "8 runs", "algos ppo, trpo",
        "envs Hopper-v2, Walker2d-v2", "over 3 iterations", "Z"}) {
    EXPECT_NE(list[0].proof.find(part), std::string::npos) << part << " in " << list[0].proof;
  }
  EXPECT_EQ(list[0].proof.find('\n'), std::string::npos);

  // Already listed: refused before anything runs, the file unchanged.
  const std::string recorded = read_file(eq);
  const auto again =
      codelevel("numerics verify --store '" + store + "' --record --equivalences '" + eq + "'");
  EXPECT_EQ(again.status, 2) << again.out;
  EXPECT_EQ(lines(again.out), 1) << again.out;
  EXPECT_NE(again.out.find("already listed"), std::string::npos) << again.out;
  EXPECT_EQ(read_file(eq), recorded);

  // The stored version resolving to this build's own: nothing to record.
  const std::string loop = tmp_ / "loop.toml";
  testing::write_file(loop, std::string("[[equivalent]]\nversion = \"") + kOld +
                                "\"\nsame_as = \"" + raw_numerics_version() +
                                "\"\nproof = \"test\"");
  const auto self =
      codelevel("numerics verify --store '" + store + "' --record --equivalences '" + loop + "'");
  EXPECT_EQ(self.status, 2) << self.out;
  EXPECT_NE(self.out.find("nothing to record"), std::string::npos) << self.out;

  // An existing file (no final newline) is appended to.
  const std::string other = tmp_ / "other.toml";
  testing::write_file(other, "[[equivalent]]\nversion = \"" + std::string(kOld) +
                                 "\"\nsame_as = \"older+float32\"\nproof = \"earlier proof\"");
  const auto chain = codelevel("numerics verify --store '" + store +
                               "' --record --runs 1 --iterations 2 --equivalences '" + other + "'");
  ASSERT_EQ(chain.status, 0) << chain.out;
  const auto chained = load_numerics_equivalences(other);
  ASSERT_EQ(chained.size(), 2u);
  EXPECT_EQ(chained[0].proof, "earlier proof");
  EXPECT_EQ(chained[1].same_as, "older+float32");  // the canonical form of the stored version
  EXPECT_NE(chained[1].proof.find("4 runs"), std::string::npos) << chained[1].proof;

  // A tampered store: reported, exit 1, nothing recorded.
  const std::string tampered =
      copy("old-tampered.db", std::string("UPDATE runs SET numerics_version = '") + kOld +
                                  "'; UPDATE episodes SET length = length + 1 WHERE idx = 0 AND "
                                  "run_id = (SELECT min(run_id) FROM runs)");
  const std::string none = tmp_ / "none.toml";
  const auto bad = codelevel("numerics verify --store '" + tampered +
                             "' --record --equivalences '" + none + "'");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("differs: iteration 0: episodes[idx=0].length stored"), std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("not recorded: 1 run(s) differ"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(none));
}

TEST_F(NumericsVerify, BadInputIsOneLineWithExit2) {
  const std::string store = copy("b.db");
  const std::string v = std::string(" --version '") + numerics_version() + "'";
  const std::string partial =
      copy("partial.db",
           "UPDATE runs SET iterations_done = 2, status = 'pending' WHERE cell = "
           "'trpo/Walker2d-v2'");
  const std::string empty = tmp_ / "empty.db";
  { Store::open_or_create(empty); }
  const std::pair<std::string, std::string> cases[] = {
      {"numerics verify --store '" + tmp_ / "missing.db" + "'", "missing.db' does not exist"},
      {"numerics verify --store '" + store + "' --version nosuch",
       "no runs of numerics version 'nosuch'"},
      {"numerics verify --store '" + store + "'",
       "holds only runs of this build's numerics version"},
      {"numerics verify --store '" + store + "'" + v + " --iterations 4",
       "--iterations 4: no run of ppo/Hopper-v2"},
      {"numerics verify --store '" + partial + "'" + v,
       "no run of trpo/Walker2d-v2 (numerics version '" + numerics_version() + "') in store '" +
           partial + "' has 3 iterations stored (most: 2)"},
      {"numerics verify --store '" + store + "'" + v + " --iterations 0", "--iterations must be"},
      {"numerics verify --store '" + store + "'" + v + " --runs 0", "--runs must be"},
      {"numerics verify --store '" + store + "'" + v + " --jobs 0", "--jobs must be"},
      {"numerics verify --store '" + empty + "'", "has no runs"},
      {"numerics verify --store '" + store + "' --bogus", "bogus"},
      {"numerics verify", "store"},
      {"numerics frob", "unknown numerics subcommand 'frob'"},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = codelevel(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("codelevel numerics: error: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << args << "\n" << r.out;
  }
  // A pending run with enough iterations stored is verified like a finished one.
  const VerifyPlan plan = plan_numerics_verify([&] {
    VerifyOptions o = options(partial, numerics_version());
    o.iterations = 2;
    return o;
  }());
  EXPECT_EQ(plan.runs.size(), 8u);
  EXPECT_THROW(plan_numerics_verify(options(partial, numerics_version())), InputError);

  const auto help = codelevel("numerics --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("verify"), std::string::npos);
  EXPECT_EQ(codelevel("numerics").status, 2);
  EXPECT_NE(codelevel("--help").out.find("numerics"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::harness
