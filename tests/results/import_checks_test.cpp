// The checks `codelevel import` makes of a stranger's results directory, one concept at a time:
// names that become paths, text that reaches a terminal, configuration values against --set text,
// a cell's numerics versions (equal or recorded as equivalent), and NaN in the store's REAL
// columns (whole directories: tests/apps/import_trust_cli_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/numerics_version.h"
#include "common/rng.h"
#include "results/cell_versions.h"
#include "results/config_cell.h"
#include "results/plain_text.h"
#include "results/real_text.h"
#include "results/results_names.h"

namespace codelevel::results {
namespace {

TEST(ResultsNames, ConfigHashesAreSixteenLowercaseHexDigits) {
  EXPECT_TRUE(is_config_hash("0922c66e488e8406"));
  EXPECT_FALSE(is_config_hash("0922C66E488E8406"));
  EXPECT_FALSE(is_config_hash("0922c66e488e840"));
  EXPECT_FALSE(is_config_hash("../../victim/own"));
  EXPECT_FALSE(is_config_hash("/tmp/victim/owned"));
  EXPECT_FALSE(is_config_hash(""));
}

TEST(ResultsNames, StudyNamesAndNumericsVersionsCannotBePaths) {
  EXPECT_TRUE(is_study_name("table2"));
  EXPECT_TRUE(is_study_name("explain-trpo-walker_v4.1"));
  for (const char* bad : {"", ".", "..", ".hidden", "a/b", "a\\b", "a b", "caf\xc3\xa9"}) {
    EXPECT_FALSE(is_study_name(bad)) << bad;
  }
  EXPECT_TRUE(is_numerics_version_name("0b9d92bb6e86+float32"));
  EXPECT_FALSE(is_numerics_version_name("foreign:x"));
  EXPECT_FALSE(is_numerics_version_name("0b9d/../x"));
  EXPECT_FALSE(is_numerics_version_name(""));
}

TEST(ResultsNames, OurRunIdShapeIsHashSeedVersion) {
  EXPECT_TRUE(has_our_run_id_shape("0922c66e488e8406-10211089094516979600-0b9d92bb6e86+float32"));
  EXPECT_TRUE(has_our_run_id_shape("0922C66E488E8406-1-x"));
  EXPECT_FALSE(has_our_run_id_shape("my-ppo-seed1"));
  EXPECT_FALSE(has_our_run_id_shape("theirs-0"));
  EXPECT_FALSE(has_our_run_id_shape("0922c66e488e8406--x"));
  EXPECT_FALSE(has_our_run_id_shape("0922c66e488e8406-12"));
}

TEST(PlainText, ControlCharactersAndBadUtf8AreNamedAndEscaped) {
  EXPECT_EQ(plain_text_problem("Hopper-v2 \xe2\x80\x94 ok \xc3\xa9"), "");
  EXPECT_EQ(plain_text_problem("a\x1b[2Jb"), "holds the control character \\x1b at byte 1");
  EXPECT_EQ(plain_text_problem("a\nb"), "holds the control character \\n at byte 1");
  EXPECT_EQ(plain_text_problem("a\nb\tc", true), "");
  EXPECT_EQ(plain_text_problem("a\n\rb", true), "holds the control character \\r at byte 2");
  EXPECT_EQ(plain_text_problem(std::string("a\0b", 3)),
            "holds the control character \\x00 at byte 1");
  EXPECT_EQ(plain_text_problem("a\xc2\x9b"), "holds the control character \\u009b at byte 1");
  EXPECT_EQ(plain_text_problem("caf\xe9"), "is not UTF-8 at byte 3");
  EXPECT_EQ(plain_text_problem("\xc0\xaf"), "is not UTF-8 at byte 0");      // overlong '/'
  EXPECT_EQ(plain_text_problem("\xed\xa0\x80"), "is not UTF-8 at byte 0");  // a surrogate
  EXPECT_EQ(escaped_text("a\x1b]0;x\x07\r\n\tb\\c\xff\xc2\x9b\xc3\xa9"),
            "a\\x1b]0;x\\x07\\r\\n\\tb\\\\c\\xff\\u009b\xc3\xa9");
}

// A configuration parsed from TOML text.
toml::table config(const std::string& text) { return toml::parse(text); }

TEST(ConfigCell, ValuesCompareAsTheirSetTextSetsThem) {
  const toml::table c = config(
      "clip_eps = 1e+32\nreward_clipping = -1.0\nvalue_clipping = true\nppo_epochs = 10\n"
      "reward_scaling = \"returns\"\nhidden_sizes = [64, 64]\n");
  EXPECT_TRUE(config_value_is(*c.get("clip_eps"), "1e+32"));
  EXPECT_TRUE(config_value_is(*c.get("clip_eps"), "1e32"));
  EXPECT_TRUE(config_value_is(*c.get("reward_clipping"), "-1"));
  EXPECT_FALSE(config_value_is(*c.get("reward_clipping"), "10"));
  EXPECT_TRUE(config_value_is(*c.get("value_clipping"), "true"));
  EXPECT_TRUE(config_value_is(*c.get("value_clipping"), "1"));
  EXPECT_FALSE(config_value_is(*c.get("value_clipping"), "false"));
  EXPECT_TRUE(config_value_is(*c.get("ppo_epochs"), "10"));
  EXPECT_FALSE(config_value_is(*c.get("ppo_epochs"), "10x"));
  EXPECT_TRUE(config_value_is(*c.get("reward_scaling"), "returns"));
  EXPECT_FALSE(config_value_is(*c.get("reward_scaling"), "none"));
  EXPECT_TRUE(config_value_is(*c.get("hidden_sizes"), "[64, 64]"));
  EXPECT_TRUE(config_value_is(*c.get("hidden_sizes"), "64,64"));
  EXPECT_FALSE(config_value_is(*c.get("hidden_sizes"), "64"));
}

TEST(ConfigCell, AnOmittedLateKeyFitsOnlyAValueNoOtherRunSetsExplicitly) {
  Study s;
  s.name = "g";
  s.agents = 1;
  s.steps = 768;
  s.algos = {"trpo"};
  s.envs = {"Walker2d-v2"};
  s.grid = {{"sigma_as_variance", {"false", "true"}}};
  const std::string base =
      "algo = \"trpo\"\nenv = \"Walker2d-v2\"\niterations = 3\nsteps_per_iteration = 256\n";
  RunConfig omitted{base, config(base), "trpo", "Walker2d-v2"};
  const std::string with = base + "sigma_as_variance = true\n";
  RunConfig set{with, config(with), "trpo", "Walker2d-v2"};
  const StudyCellFit fit(s, {&omitted, &set});
  const Cell off{"trpo", "Walker2d-v2", {{"sigma_as_variance", "false"}}};
  const Cell on{"trpo", "Walker2d-v2", {{"sigma_as_variance", "true"}}};
  EXPECT_EQ(fit.mismatch(omitted, off), "");
  EXPECT_EQ(fit.mismatch(set, on), "");
  EXPECT_NE(fit.mismatch(set, off).find("has sigma_as_variance = 'true', the cell 'false'"),
            std::string::npos);
  EXPECT_NE(fit.mismatch(omitted, on).find("omits sigma_as_variance"), std::string::npos);
  // Another budget is another study's run.
  s.steps = 1024;
  const StudyCellFit other(s, {&omitted});
  EXPECT_NE(other.mismatch(omitted, off).find("3 iterations"), std::string::npos);
}

TEST(ConfigCell, ConfigurationMustHashToItsNameAndBeToml) {
  const std::string text = "algo = \"ppo\"\nenv = \"Hopper-v2\"\n";
  EXPECT_THROW(check_run_config(text, "0000000000000000", "c.toml"), InputError);
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  EXPECT_EQ(check_run_config(text, hash, "c.toml").algo, "ppo");
}

TEST(CellVersions, ACellHoldsOneNumericsVersionOrEquivalentOnes) {
  const auto eq = load_numerics_equivalences(numerics_equivalences_path());
  ASSERT_FALSE(eq.empty());
  const std::string newer = eq.front().version;
  const std::string older = canonical_numerics_version(newer, eq);
  ASSERT_NE(newer, older);
  std::vector<CellMember> m = {{"s", "ppo/Hopper-v2", 0, "a", older, "x:2"},
                               {"s", "ppo/Hopper-v2", 1, "b", newer, "x:3"},
                               {"s", "trpo/Hopper-v2", 0, "c", "0123456789ab+float32", "x:4"}};
  EXPECT_NO_THROW(check_cell_members(m, "import"));
  m.push_back({"s", "ppo/Hopper-v2", 2, "d", "0123456789ab+float32", "x:5"});
  try {
    check_cell_members(m, "import");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "import: study 's', cell 'ppo/Hopper-v2' would hold runs of numerics version '" +
                  older + "' (x:2) and '0123456789ab+float32' (x:5); a cell holds runs of one " +
                  "numerics version, nothing was written");
  }
  m.pop_back();
  m.push_back({"s", "ppo/Hopper-v2", 1, "e", older, "x:6"});  // replicate 1 twice
  EXPECT_THROW(check_cell_members(m, "import"), InputError);
  m.pop_back();
  m.push_back({"s", "trpo/Hopper-v2", 1, "a", older, "x:7"});  // run a in two cells
  EXPECT_THROW(check_cell_members(m, "import"), InputError);
}

// NaN is stored as text and read back; a zero loses its sign in SQLite, so compares unsigned.
TEST(RealText, NanIsStoredAsTextAndReadBack) {
  Db db(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.exec("CREATE TABLE t (v REAL NOT NULL)");
  Stmt ins(db, "INSERT INTO t (v) VALUES (?)");
  for (double v :
       {1.5, -0.0, std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()}) {
    ins.reset();
    bind_real(ins, 1, v);
    ins.run();
  }
  Stmt q(db, "SELECT v FROM t ORDER BY rowid");
  std::vector<std::string> got;
  while (q.step()) got.push_back(stored_real_text(q, 0));
  EXPECT_EQ(got, (std::vector<std::string>{"1.5", "0", "inf", "nan", "-nan"}));
  Stmt t(db, "SELECT v FROM t WHERE rowid = 4");
  ASSERT_TRUE(t.step());
  EXPECT_TRUE(std::isnan(stored_real(t, 0)));
  EXPECT_EQ(t.real(0), 0.0);  // what sqlite3_column_double makes of the text
}

// A text in a REAL column spells a number only as a decimal, inf or nan: hexadecimal "0x10" (which
// strtod reads as 16) and words are NaN, so a report sees them as non-finite.
TEST(RealText, HexadecimalAndOtherTextAreNoNumber) {
  Db db(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  Stmt q(db, "SELECT '0x10', '2.5', 'NaN', '-inf', 'ten', ' 1', '1e999'");
  ASSERT_TRUE(q.step());
  EXPECT_TRUE(std::isnan(stored_real(q, 0)));
  EXPECT_EQ(stored_real(q, 1), 2.5);
  EXPECT_TRUE(std::isnan(stored_real(q, 2)));
  EXPECT_EQ(stored_real(q, 3), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(stored_real(q, 4)));
  EXPECT_TRUE(std::isnan(stored_real(q, 5)));
  EXPECT_TRUE(std::isnan(stored_real(q, 6)));
}

}  // namespace
}  // namespace codelevel::results
