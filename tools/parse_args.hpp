// Parsing of the command line's own value syntaxes (rows of int16, t values),
// shared by the knot subcommands. Throws UsageError with a one-line reason.
#pragma once

#include "splines/fixed.hpp"
#include "splines/segment.hpp"

#include <string>
#include <vector>

namespace knot::cli {

// "10,-20,30" -> {10,-20,30}; every entry an int16.
std::vector<int> parse_row(const std::string& text);

// An integer 0..32768, a hex word such as 0x4000, or a fraction such as 0.5 (0..1).
Param parse_param(const std::string& text);

// A whole decimal number in [lo, hi], for flags CLI11 reads as strings.
long long parse_int(const std::string& text, long long lo, long long hi, const std::string& what);

// --from/--to as the demo commands take them: each optional (default: the
// whole of 0..last), both inclusive, from <= to.
struct FrameRange {
    Frame from = 0;
    Frame to = 0;
};
FrameRange parse_frame_range(const std::string& from, const std::string& to, Frame last);

// A binary output to stdout ("FLAG -") when stdout is a terminal: a usage
// error, before anything is written to it.
void refuse_terminal_stdout(const std::string& flag, const std::string& value);

// Refuses an output whose name has an extension other than ext (".png";
// case aside): a name that says otherwise is a mistake, not a PNG under
// another name. Names without an extension pass (and "-", /dev/null).
void refuse_other_extension(const std::string& flag, const std::string& path,
                            const std::string& ext, const std::string& what_is_written);

// --tracks FILE of the commands that run the demo's tracks: one wording.
inline constexpr const char* kTracksOptionHelp =
    "a track file: its tracks replace the built-in ones, the others stay (see knot tracks dump)";

} // namespace knot::cli
