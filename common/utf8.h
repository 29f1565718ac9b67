// Decoding one UTF-8 sequence, for the code that checks or escapes text from outside
// (common/printable.h, results/plain_text.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace codelevel {

// The length (1..4) of the valid UTF-8 sequence that starts at `text[i]`, with its code point in
// `code`; 0 if none starts there (a stray continuation byte, a truncated sequence, an overlong
// form, a surrogate or a code point above U+10FFFF). `i` must be < text.size().
std::size_t utf8_sequence(std::string_view text, std::size_t i, std::uint32_t& code);

}  // namespace codelevel
