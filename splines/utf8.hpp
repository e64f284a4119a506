// Well-formed UTF-8, the one definition knot checks text against: track files
// must be UTF-8, and messages escape whatever is not.
#pragma once

#include <cstddef>
#include <string_view>

namespace knot {

// The length (1 to 4) of the well-formed UTF-8 sequence starting at s[i], or
// 0: a stray continuation byte, a sequence cut short, an overlong form, a
// UTF-16 surrogate or a code point past U+10FFFF.
constexpr std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = b(0);
    if (c < 0x80) return 1;
    const std::size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                          : c >= 0xe0 && c <= 0xef ? 3
                          : c >= 0xf0 && c <= 0xf4 ? 4
                                                   : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((b(k) & 0xc0) != 0x80) return 0;
    if (c == 0xe0 && b(1) < 0xa0) return 0;  // overlong
    if (c == 0xed && b(1) >= 0xa0) return 0; // UTF-16 surrogates
    if (c == 0xf0 && b(1) < 0x90) return 0;  // overlong
    if (c == 0xf4 && b(1) >= 0x90) return 0; // past U+10FFFF
    return n;
}

// The code point of the n-byte well-formed sequence at s[i].
constexpr char32_t utf8_code_point(std::string_view s, std::size_t i, std::size_t n) {
    const auto b = [&](std::size_t k) {
        return static_cast<char32_t>(static_cast<unsigned char>(s[i + k]));
    };
    if (n == 1) return b(0);
    char32_t cp = b(0) & (0x7fu >> n);
    for (std::size_t k = 1; k < n; ++k)
        cp = cp << 6 | (b(k) & 0x3f);
    return cp;
}

// A character a message must not print as it is: a control (C0, DEL, C1),
// or one that turns or breaks the line on a terminal (bidirectional marks,
// embeddings, overrides and isolates, the line and paragraph separators, the
// byte-order mark), so a file name or token cannot make a message lie.
constexpr bool unprintable(char32_t cp) {
    return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f) || cp == 0x061c || cp == 0x200e ||
           cp == 0x200f || (cp >= 0x2028 && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069) ||
           cp == 0xfeff;
}

// The offset of the first byte that is not part of well-formed UTF-8, or npos.
constexpr std::size_t first_bad_utf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8_sequence_length(s, i);
        if (n == 0) return i;
        i += n;
    }
    return std::string_view::npos;
}

} // namespace knot
