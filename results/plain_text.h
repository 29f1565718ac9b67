// Text from a stranger that may reach a terminal or a report: valid UTF-8 without control
// characters (C0, DEL, C1: ESC, NUL, newlines, tabs, CSI), and the escaped form in which an error
// message shows any other text.
#pragma once

#include <string>

namespace codelevel::results {

// "" if `text` is valid UTF-8 without control characters (but line feeds and tabs if `lines`:
// multi-line text such as a study's description), else what is wrong with it ("is not UTF-8 at
// byte 3", "holds the control character \x1b at byte 0").
std::string plain_text_problem(const std::string& text, bool lines = false);

// `text` with every control character and every byte that is not part of valid UTF-8 written as
// an escape (\n, \t, \x1b, \u009b), so that it can be shown on one line of a terminal.
std::string escaped_text(const std::string& text);

}  // namespace codelevel::results
