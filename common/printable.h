// Text from files and stores echoed to a terminal or into a report (error messages, study
// descriptions, failure reasons, host names) with its control characters made visible, so that a
// stored newline cannot forge a line and an escape sequence cannot drive the terminal.
#pragma once

#include <string>
#include <string_view>

namespace codelevel {

// `text` with every control character escaped: \n, \r, \t, \\x1b-style \xHH for the other C0
// characters and DEL, \u0080-style for the C1 characters (U+0080..U+009F), \xHH for each byte
// that is not part of valid UTF-8. Other text, backslashes included, is unchanged.
std::string printable(std::string_view text);

// As printable, but keeps line feeds (and tabs): for multi-line text such as a whole report.
std::string printable_lines(std::string_view text);

}  // namespace codelevel
