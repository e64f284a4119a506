// File names in messages (see shown_path.hpp).
#include "splines/shown_path.hpp"

#include "splines/utf8.hpp"

#include <cstddef>

namespace knot {

namespace {

// The length of the well-formed UTF-8 sequence at s[i] that prints as it is
// (utf8.hpp's unprintable), or 0.
std::size_t plain_char(std::string_view s, std::size_t i) {
    const std::size_t n = utf8_sequence_length(s, i);
    return n == 0 || unprintable(utf8_code_point(s, i, n)) ? 0 : n;
}

bool plain(std::string_view s) {
    if (!s.empty() && s[0] == '"') return false;
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = plain_char(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

// s with every byte that plain_char refuses as a C escape; inside quotes also
// the quote and the backslash, so the quoted text reads back unambiguously.
std::string escaped(std::string_view s, bool quoted) {
    static const char hex[] = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = plain_char(s, i);
        const char c = s[i];
        if (quoted && (c == '"' || c == '\\')) {
            out += '\\';
            out += c;
        } else if (n > 0) {
            out.append(s.substr(i, n));
            i += n;
            continue;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else {
            const auto u = static_cast<unsigned char>(c);
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        }
        ++i;
    }
    return out;
}

} // namespace

std::string shown_path(std::string_view path) {
    if (plain(path)) return std::string(path);
    return '"' + escaped(path, true) + '"';
}

std::string one_line(std::string_view text) {
    return escaped(text, false);
}

} // namespace knot
