// The prose measure of the committed reports (scripts/sentence-lengths.sh) on a hand-counted file:
// sentences end at '.', '!', '?' or ':' before a space or a line end, or at the end of a
// paragraph or list item; code, tables and headings are not prose; a paragraph (not a list item)
// of 5 sentences or more is counted as one a reader has to parse.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "../harness/harness_test_util.h"
#include "cli_run.h"
#include "common/data_path.h"

namespace {

using codelevel::harness::testing::TempDir;
using codelevel::harness::testing::write_file;

TEST(SentenceLengthsScript, CountsSentencesWordsAndLongParagraphs) {
  TempDir dir;
  // Not prose: the heading, the table row and the code block. Paragraphs of 5 sentences or more:
  // the last one only (the list item has 2, the first paragraph 3).
  write_file(dir / "r.md",
             "# A heading. With. Five. Sentences. Here.\n\n"
             "One two three. Four five!\nSix\n\n"
             "- Seven eight: nine.\n\n"
             "| a. | b. | c. | d. | e. |\n\n"
             "```\nx. y. z. w. v.\n```\n\n"
             "A. B. C. D. E.\n");
  const codelevel::testing::Result r = codelevel::testing::run_shell(
      "'" + codelevel::data_path("scripts/sentence-lengths.sh") + "' '" + dir / "r.md" + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  // 10 sentences of 3, 2, 1 ("One two three.", "Four five!", "Six"), 2, 1 ("Seven eight:",
  // "nine.") and 1 x 5 words: sorted 1 x 7, 2, 2, 3. Median (the 5th) 1, p90 (the 9th) 2, max 3,
  // none over 40. A sentence followed by another is not one word longer for the space between.
  const std::string line = r.output.substr(r.output.find("\nall") + 1);
  EXPECT_EQ(line.substr(0, 3), "all") << r.output;
  std::string fields;
  for (std::size_t i = 3; i < line.size(); ++i) {
    if (line[i] != ' ' || (!fields.empty() && fields.back() != ' ')) fields += line[i];
  }
  EXPECT_EQ(fields, "10 1 2 3 0 1\n") << r.output;
}

// The goal of the report as a document: no sentence of the README or of a committed report has
// more than 40 words (the script's ">40" column, summed over every file).
TEST(SentenceLengthsScript, NoCommittedSentenceHasMoreThanFortyWords) {
  const codelevel::testing::Result r = codelevel::testing::run_shell(
      "'" + codelevel::data_path("scripts/sentence-lengths.sh") + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::size_t all = r.output.find("\nall ");
  ASSERT_NE(all, std::string::npos) << r.output;
  std::istringstream fields(r.output.substr(all + 5));
  long sentences = 0, median = 0, p90 = 0, max = 0, over40 = -1;
  fields >> sentences >> median >> p90 >> max >> over40;
  EXPECT_GT(sentences, 1000) << r.output;  // README.md and the reports were read
  EXPECT_EQ(over40, 0) << r.output;
  EXPECT_LE(max, 40) << r.output;
}

}  // namespace
