// A file name as error messages and summaries show it: unchanged when it is
// plain text, quoted with C escapes when it holds a byte that would break the
// message's one line or speak to the terminal (a newline, ESC, DEL, a C1
// control, a byte that is not UTF-8). Every message that names a path shows
// it through here.
#pragma once

#include <string>
#include <string_view>

namespace knot {

// "frames/a.png" stays frames/a.png; "a<newline>b" becomes "a\nb" in double
// quotes, ESC becomes \x1b, a backslash or a double quote inside the quotes
// is escaped. A plain name that starts with a double quote is quoted too, so
// no plain name can pass for a quoted one.
std::string shown_path(std::string_view path);

// A whole message made one line for the terminal: the bytes shown_path
// escapes are escaped the same way, nothing is quoted. The last guard where
// knot prints an error, for what no path function saw (a flag's value).
std::string one_line(std::string_view text);

} // namespace knot
