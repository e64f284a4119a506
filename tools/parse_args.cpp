// Value syntaxes of the knot command line.
#include "tools/parse_args.hpp"

#include "splines/decimal.hpp"
#include "splines/shown_path.hpp"
#include "tools/commands.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

namespace knot::cli {

namespace {

bool parse_whole(const std::string& s, int base, long long& out) {
    if (s.empty()) return false;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    auto [p, ec] = std::from_chars(b, e, out, base);
    return ec == std::errc{} && p == e;
}

} // namespace

std::vector<int> parse_row(const std::string& text) {
    std::vector<int> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        long long v = 0;
        if (!parse_whole(item, 10, v))
            throw UsageError("bad row '" + text + "': '" + item + "' is not a whole number");
        if (v < kValueMin || v > kValueMax)
            throw UsageError("bad row '" + text + "': " + item +
                             " is outside the int16 range -32768..32767");
        out.push_back(static_cast<int>(v));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() > static_cast<std::size_t>(kMaxDims))
        throw UsageError("bad row '" + text + "': at most " + std::to_string(kMaxDims) +
                         " dimensions");
    return out;
}

Param parse_param(const std::string& text) {
    long long v = 0;
    const std::string bad = "bad t '" + text +
                            "': expected 0..32768, a hex word like 0x4000 "
                            "or a fraction like 0.5";
    if (text.size() > 2 && (text[0] == '0') && (text[1] == 'x' || text[1] == 'X')) {
        if (!parse_whole(text.substr(2), 16, v)) throw UsageError(bad);
    } else if (text.find('.') != std::string::npos) {
        // A fraction: digits '.' digits, 0..1 inclusive as written (exactly,
        // as track files read numbers: 1.00000000000000000001 is above 1).
        for (char c : text)
            if (!(c == '.' || (c >= '0' && c <= '9'))) throw UsageError(bad);
        const DecimalResult r = parse_decimal(text, DecimalScale{kParamOne, 1});
        if (r.status == DecimalStatus::too_long || r.status == DecimalStatus::too_precise)
            throw UsageError("bad t '" + text + "': at most " + std::to_string(kMaxDecimalDigits) +
                             " significant digits and " + std::to_string(kMaxFractionDigits) +
                             " after the point");
        if (r.status != DecimalStatus::ok || r.raw < 0 || r.raw > kParamOne ||
            (r.raw == kParamOne && r.residue > 0))
            throw UsageError(bad);
        v = r.raw;
    } else if (!parse_whole(text, 10, v)) {
        throw UsageError(bad);
    } else if (v == 1) {
        // 1 reads as 1.0 to a person and as 1/32768 to the parser: neither is guessed.
        throw UsageError(
            "ambiguous t '1': write 1.0 for the end of the segment (32768) or 0x1 for raw 1/32768");
    }
    if (v < 0 || v > kParamOne) throw UsageError(bad);
    return static_cast<Param>(v);
}

long long parse_int(const std::string& text, long long lo, long long hi, const std::string& what) {
    long long v = 0;
    if (!parse_whole(text, 10, v) || v < lo || v > hi)
        throw UsageError("bad " + what + " '" + text + "': expected a whole number " +
                         std::to_string(lo) + ".." + std::to_string(hi));
    return v;
}

FrameRange parse_frame_range(const std::string& from, const std::string& to, Frame last) {
    FrameRange r{0, last};
    if (!from.empty()) r.from = static_cast<Frame>(parse_int(from, 0, last, "--from"));
    if (!to.empty()) r.to = static_cast<Frame>(parse_int(to, 0, last, "--to"));
    if (r.from > r.to)
        throw UsageError("bad range: --from " + std::to_string(r.from) + " is after --to " +
                         std::to_string(r.to));
    return r;
}

void refuse_other_extension(const std::string& flag, const std::string& path,
                            const std::string& ext, const std::string& what_is_written) {
    std::string lower = std::filesystem::path(path).extension().string();
    for (char& c : lower)
        c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (!lower.empty() && lower != ext)
        throw UsageError(flag + " " + shown_path(path) + ": " + what_is_written +
                         " only (name the file " + ext + ")");
}

void refuse_terminal_stdout(const std::string& flag, const std::string& value) {
    if (value == "-" && ::isatty(STDOUT_FILENO) == 1)
        throw UsageError(flag + " -: stdout is a terminal; redirect it to a file or a pipe");
}

} // namespace knot::cli
