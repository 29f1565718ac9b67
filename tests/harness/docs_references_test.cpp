// The documents' pointers into BENCHMARKS.md lead somewhere: every `BENCHMARKS "Section"` (or
// `BENCHMARKS.md, "Section"`) names a heading BENCHMARKS.md has, and every "BENCHMARKS ...,
// session N" names a heading with that session. The campaign's history moved out of BENCHMARKS.md
// into reference/results/campaign-history.md; README.md still sent readers to "BENCHMARKS.md,
// session 15" for it.
#include <gtest/gtest.h>

#include <cctype>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/data_path.h"
#include "harness_test_util.h"

namespace codelevel::harness {
namespace {

using testing::read_file;

// The section names `text` cites in BENCHMARKS: the quoted name of `BENCHMARKS "X"` and
// `BENCHMARKS.md, "X"`, and "session N" of `BENCHMARKS.md, session N` (line breaks as spaces).
std::vector<std::string> benchmarks_citations(std::string text) {
  for (char& c : text) c = c == '\n' ? ' ' : c;
  std::vector<std::string> out;
  static const std::regex quoted(R"re(BENCHMARKS(?:\.md)?,? +"([^"]+)")re");
  static const std::regex session(R"re(BENCHMARKS(?:\.md)?, +([Ss]ession +[0-9]+))re");
  for (const std::regex* re : {&quoted, &session}) {
    for (std::sregex_iterator it(text.begin(), text.end(), *re), end; it != end; ++it) {
      out.push_back((*it)[1].str());
    }
  }
  return out;
}

// Whether `markdown` has a heading line (starting with '#') that contains `name`, ignoring the
// case of its first letter ("session 15" matches "### Session 15 (...)").
bool has_heading(const std::string& markdown, const std::string& name) {
  std::string lower = name;
  lower[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lower[0])));
  std::string upper = name;
  upper[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(upper[0])));
  std::stringstream ss(markdown);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.rfind("#", 0) != 0) continue;
    if (line.find(lower) != std::string::npos || line.find(upper) != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(DocsReferences, CitationsAreTheQuotedNamesAndSessions) {
  const auto cited = benchmarks_citations(
      "costs (BENCHMARKS \"Cost estimates\"); see BENCHMARKS.md, \"Fuzzing (issue 31)\" and\n"
      "BENCHMARKS.md, session 15: more. BENCHMARKS.md alone is no citation.");
  EXPECT_EQ(cited,
            (std::vector<std::string>{"Cost estimates", "Fuzzing (issue 31)", "session 15"}));
  const std::string md = "# t\n## Cost estimates (issue 17)\ntext with session 15\n### Session 9\n";
  EXPECT_TRUE(has_heading(md, "Cost estimates"));
  EXPECT_TRUE(has_heading(md, "session 9"));
  EXPECT_FALSE(has_heading(md, "session 15"));  // in the text, not in a heading
  EXPECT_FALSE(has_heading(md, "Fuzzing (issue 31)"));
}

TEST(DocsReferences, EveryBenchmarksCitationNamesOneOfItsHeadings) {
  const std::string benchmarks = read_file(data_path("BENCHMARKS.md"));
  ASSERT_FALSE(benchmarks.empty());
  int checked = 0;
  for (const char* doc : {"README.md", "reference/results/README.md", "reference/studies/README.md",
                          "harness/README.md", "reference/results/campaign-history.md"}) {
    for (const std::string& name : benchmarks_citations(read_file(data_path(doc)))) {
      EXPECT_TRUE(has_heading(benchmarks, name))
          << doc << " cites BENCHMARKS \"" << name << "\", which has no such heading";
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace codelevel::harness
