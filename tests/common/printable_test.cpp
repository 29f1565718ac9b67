// Control characters of echoed text made visible (common/printable.h): a stored newline or
// escape sequence cannot forge a line or drive the terminal; other text is unchanged.
#include "common/printable.h"

#include <gtest/gtest.h>

namespace codelevel {
namespace {

TEST(Printable, EscapesControlCharactersOnly) {
  EXPECT_EQ(printable("plain text, \\ and \"quotes\""), "plain text, \\ and \"quotes\"");
  EXPECT_EQ(printable("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(printable("\x1b[31mred\x1b[0m"), "\\x1b[31mred\\x1b[0m");
  EXPECT_EQ(printable(std::string("nul\0del\x7f", 8)), "nul\\x00del\\x7f");
  // UTF-8 stays; C1 controls (CSI is U+009B) and bytes that are not UTF-8 are escaped.
  EXPECT_EQ(printable("Humanoid – 95% CI µ"), "Humanoid – 95% CI µ");
  EXPECT_EQ(printable("\xc2\x9b"
                      "2J"),
            "\\u009b2J");
  EXPECT_EQ(printable("\x9b"
                      "2J \xff"),
            "\\x9b2J \\xff");
  EXPECT_EQ(printable("\xe2\x82"), "\\xe2\\x82");  // a cut sequence
}

TEST(Printable, LinesKeepTheirLineFeeds) {
  EXPECT_EQ(printable_lines("# Report\n\n| a\t| b |\n\x1b]0;title\x07"),
            "# Report\n\n| a\t| b |\n\\x1b]0;title\\x07");
}

}  // namespace
}  // namespace codelevel
