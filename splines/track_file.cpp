// Track file parser and writer. One line at a time: a "track" header or a key.
// Every problem becomes a Diagnostic with its line and column; a track with
// any problem is left out of the set (and its later build errors are not
// reported, since its keys are incomplete).
#include "splines/track_file.hpp"

#include "splines/decimal.hpp"
#include "splines/orientation.hpp"
#include "splines/shown_path.hpp"
#include "splines/utf8.hpp"

#include <algorithm>

namespace knot {

namespace {

constexpr DecimalScale kDegrees{8192, 45}; // 65536 binary angle units per 360 degrees
constexpr DecimalScale kTcbScale{kTcbOne, 1};

DecimalScale value_scale(const Track& t) {
    if (t.angle) return kDegrees;
    return {std::int64_t{1} << std::clamp(t.q, 0, 15), 1};
}

std::string q_text(const Track& t) {
    if (t.orientation) return "orientation";
    return t.angle ? "angle" : "q=" + std::to_string(t.q);
}

struct Token {
    std::string_view text;
    int column = 0;
};

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

bool looks_numeric(std::string_view s) {
    return !s.empty() &&
           ((s[0] >= '0' && s[0] <= '9') || s[0] == '+' || s[0] == '-' || s[0] == '.');
}

// nan, inf, infinity (any case, optional sign): what a float printer writes,
// never a number in a track file.
bool not_a_number(std::string_view s) {
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
    std::string lower;
    for (char c : s.substr(0, 9))
        lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c);
    return s.size() <= 8 && (lower == "nan" || lower == "inf" || lower == "infinity");
}

// A token in a place where numbers go: a number, or a non-number that a
// person meant as one.
bool number_like(std::string_view s) {
    return looks_numeric(s) || not_a_number(s);
}

} // namespace

bool valid_track_name(std::string_view s) {
    if (s.empty() || s.size() > kMaxTrackNameLength) return false;
    const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    if (!letter(s[0]) && s[0] != '_') return false;
    return std::all_of(s.begin(), s.end(), [&](char c) {
        return letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    });
}

namespace {

// What a key line starts with (a frame, seconds, beats or rows, perhaps
// malformed): a digit, sign or point, perhaps after the b or r of beats and
// rows; or a non-number meant as one. Anything else is no key at all.
bool time_like(std::string_view s) {
    if (not_a_number(s)) return true;
    const auto sign = [&] {
        if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
    };
    sign(); // "-b4": a misplaced sign, still meant as a time
    if (!s.empty() && (s[0] == 'b' || s[0] == 'r')) s.remove_prefix(1);
    sign();
    return !s.empty() && ((s[0] >= '0' && s[0] <= '9') || s[0] == '.');
}

// A token as messages show it: its first 40 characters (UTF-8 kept whole),
// an unprintable character (utf8.hpp) or a byte that is no UTF-8 as '?', so
// the message stays one line, reads as written and says nothing to the
// terminal.
std::string quoted(std::string_view s) {
    std::string out = "'";
    std::size_t i = 0;
    for (int shown = 0; i < s.size() && shown < 40; ++shown) {
        const std::size_t n = utf8_sequence_length(s, i);
        if (n == 0 || unprintable(utf8_code_point(s, i, n)))
            out += '?';
        else
            out.append(s.substr(i, n));
        i += n == 0 ? 1 : n;
    }
    if (i < s.size()) out += "...";
    return out + "'";
}

class Parser {
  public:
    Parser(std::string_view text, const std::string& file, const std::vector<TrackSpec>* schema,
           MissingTracks missing)
        : text_(text), file_(file), schema_(schema), missing_(missing) {}

    ParsedTracks run() {
        std::size_t pos = 0;
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos = 3; // a UTF-8 byte-order mark
        if (!text_file()) return std::move(result_);
        int line_no = 0;
        while (pos < text_.size() && !stopped_) {
            std::size_t end = text_.find('\n', pos);
            if (end == std::string_view::npos) end = text_.size();
            ++line_no;
            line(text_.substr(pos, end - pos), line_no);
            pos = end + 1;
        }
        last_line_ = std::max(line_no, 1);
        finish_track();
        result_.set.timeline = timeline_;
        if (schema_ != nullptr && !stopped_ && missing_ == MissingTracks::error) report_missing();
        return std::move(result_);
    }

  private:
    // A UTF-16 file, a binary one (gzip, an image), one in another encoding
    // (Latin-1), a Rocket project or one of CR line ends is one error, not
    // one "unknown line" a line.
    bool text_file() {
        using namespace std::string_view_literals;
        // The line and column of byte `at`, as the parser counts them (a
        // UTF-8 byte-order mark is not in the first line's columns).
        const std::size_t utf8_bom = text_.starts_with("\xEF\xBB\xBF") ? 3 : 0;
        const auto refuse = [&](std::size_t at, const std::string& what, const char* expected) {
            const std::size_t line_start = text_.rfind('\n', at) + 1; // 0 when none
            error(static_cast<int>(1 + std::count(text_.begin(),
                                                  text_.begin() + static_cast<std::ptrdiff_t>(at),
                                                  '\n')),
                  static_cast<int>(at - line_start + 1 - (line_start == 0 ? utf8_bom : 0)), what,
                  expected);
            stopped_ = true;
            return false;
        };
        if (text_.starts_with("\xFF\xFE\0\0"sv) || text_.starts_with("\0\0\xFE\xFF"sv))
            return refuse(0, "not a text file knot reads: UTF-32 (its byte-order mark)",
                          "UTF-8 text");
        if (text_.starts_with("\xFF\xFE"sv) || text_.starts_with("\xFE\xFF"sv))
            return refuse(0, "not a text file knot reads: UTF-16 (its byte-order mark)",
                          "UTF-8 text");
        // A Rocket project given where a track file goes.
        const std::size_t start = text_.find_first_not_of(" \t\r\n", utf8_bom);
        if (start != std::string_view::npos)
            for (const std::string_view xml : {"<?xml"sv, "<sync"sv, "<rootElement"sv, "<tracks"sv})
                if (text_.substr(start).starts_with(xml))
                    return refuse(start, "an XML file (a Rocket project?), not a track file",
                                  "a knot track file; knot tracks import-rocket reads Rocket "
                                  "projects");
        if (const std::size_t nul = text_.find('\0'); nul != std::string_view::npos)
            return refuse(nul, "not a text file: a NUL byte", "UTF-8 text");
        if (const std::size_t bad = first_bad_utf8(text_); bad != std::string_view::npos) {
            static const char hex[] = "0123456789ABCDEF";
            const auto byte = static_cast<unsigned char>(text_[bad]);
            return refuse(bad,
                          std::string("not UTF-8 text: byte 0x") + hex[byte >> 4] + hex[byte & 15] +
                              " (another encoding, such as Latin-1, or a binary file)",
                          "UTF-8 text");
        }
        // Lines ended by CR alone (classic Mac OS) are one line to the parser.
        for (std::size_t cr = text_.find('\r'); cr != std::string_view::npos;
             cr = text_.find('\r', cr + 1))
            if (cr + 1 == text_.size() || text_[cr + 1] != '\n')
                return refuse(cr, "a carriage return that ends no line (classic Mac OS line ends?)",
                              "lines ended by LF or CR LF");
        return true;
    }

    // One line however many are missing: an empty file is one error, not 32.
    void report_missing() {
        std::vector<const TrackSpec*> missing;
        for (const TrackSpec& spec : *schema_)
            if (std::find(seen_.begin(), seen_.end(), spec.name) == seen_.end())
                missing.push_back(&spec);
        if (missing.size() == 1) {
            const TrackSpec& spec = *missing.front();
            error(last_line_, 1, "missing track '" + spec.name + "'",
                  "a 'track " + spec.name + " dims=" + std::to_string(spec.dims) +
                      (spec.angle ? " angle" : "") + (spec.orientation ? " orientation" : "") +
                      "' section");
        } else if (missing.size() > 1) {
            std::string names;
            for (const TrackSpec* spec : missing)
                names += (names.empty() ? "'" : ", '") + spec->name + "'";
            error(last_line_, 1, "missing " + std::to_string(missing.size()) + " tracks: " + names,
                  "a 'track NAME' section for each");
        }
    }

    void error(int line, int column, std::string message, std::string expected) {
        if (stopped_) return;
        if (static_cast<int>(result_.diagnostics.size()) + 1 >= kMaxDiagnostics) {
            result_.diagnostics.push_back(
                {file_, line, column, "too many errors, stopping here",
                 "at most " + std::to_string(kMaxDiagnostics) + " errors"});
            stopped_ = true;
            return;
        }
        result_.diagnostics.push_back(
            {file_, line, column, std::move(message), std::move(expected)});
        failed_ = true; // whichever track is open is now incomplete
    }

    void line(std::string_view text, int line_no) {
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1); // CRLF counts as LF
        if (text.size() > kMaxLineLength) {
            error(line_no, static_cast<int>(kMaxLineLength) + 1,
                  "line is " + std::to_string(text.size()) + " characters long",
                  "at most " + std::to_string(kMaxLineLength) + " characters a line");
            return;
        }
        if (const std::size_t hash = text.find('#'); hash != std::string_view::npos)
            text = text.substr(0, hash);
        tokens_.clear();
        for (std::size_t i = 0; i < text.size();) {
            if (is_space(text[i])) {
                ++i;
                continue;
            }
            const std::size_t b = i;
            while (i < text.size() && !is_space(text[i]))
                ++i;
            tokens_.push_back({text.substr(b, i - b), static_cast<int>(b) + 1});
        }
        end_column_ = static_cast<int>(text.size()) + 1;
        if (tokens_.empty()) return;
        if (tokens_[0].text == "track")
            header(line_no);
        else if (tokens_[0].text == "timeline")
            timeline(line_no);
        else if (time_like(tokens_[0].text))
            key(line_no);
        else
            error(line_no, tokens_[0].column, "unknown line starting " + quoted(tokens_[0].text),
                  "'track NAME ...', 'timeline ...' or a key: a time, then values");
    }

    // ---- headers -------------------------------------------------------

    void finish_track() {
        if (!open_) return;
        open_ = false;
        if (!failed_ && track_.keys.empty())
            error(header_line_, 1, "track '" + track_.name + "' has no keys",
                  "at least one key line after the header");
        if (failed_) return;
        for (const TrackIssue& is : try_build_track(track_)) {
            const bool at_key = is.line > 0;
            error(at_key ? is.line : header_line_, at_key ? is.column : 1, is.message, is.expected);
        }
        if (!failed_) result_.set.tracks.push_back(std::move(track_));
    }

    void header(int line_no) {
        finish_track();
        open_ = true;
        failed_ = false;
        keys_usable_ = true;
        has_last_frame_ = false;
        track_ = Track{};
        header_line_ = line_no;
        if (++track_count_ > kMaxTracks) {
            error(line_no, 1, "too many tracks",
                  "at most " + std::to_string(kMaxTracks) + " tracks");
            stopped_ = true;
            return;
        }
        if (tokens_.size() < 2) {
            error(line_no, end_column_, "missing track name",
                  "'track NAME' followed by attributes");
            keys_usable_ = false;
            return;
        }
        const Token& name = tokens_[1];
        if (!valid_track_name(name.text)) {
            error(line_no, name.column, "invalid track name " + quoted(name.text),
                  "a name of at most " + std::to_string(kMaxTrackNameLength) +
                      " letters, digits, '_', '.' or '-' starting with a letter or '_'");
        } else if (const auto it = std::find(seen_.begin(), seen_.end(), name.text);
                   it != seen_.end()) {
            error(line_no, name.column,
                  "duplicate track '" + std::string(name.text) + "', first defined on line " +
                      std::to_string(seen_lines_[static_cast<std::size_t>(it - seen_.begin())]),
                  "each track once");
        } else {
            seen_.emplace_back(name.text);
            seen_lines_.push_back(line_no);
        }
        track_.name = std::string(name.text.substr(0, kMaxTrackNameLength));
        const TrackSpec* spec = nullptr;
        if (schema_ != nullptr && valid_track_name(name.text)) {
            for (const TrackSpec& s : *schema_)
                if (s.name == name.text) spec = &s;
            if (spec == nullptr)
                error(line_no, name.column, "unknown track '" + track_.name + "'",
                      "one of " + schema_names());
        }
        attributes(line_no, spec);
    }

    std::string schema_names() const {
        std::string s;
        const std::size_t n = schema_->size();
        for (std::size_t i = 0; i < n && i < 12; ++i)
            s += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + (*schema_)[i].name;
        if (n > 12) s += ", ...";
        return n == 0 ? "no track (the schema is empty)" : s;
    }

    // Splits a NAME=VALUE token of a header line (has_arg: there was an '='),
    // refusing a NAME given twice on the line; false: skip the token.
    bool take_attribute(int line_no, const Token& tok, std::vector<std::string_view>& given,
                        std::string_view& attr, std::string_view& arg, bool& has_arg) {
        const std::size_t eq = tok.text.find('=');
        attr = tok.text.substr(0, eq);
        has_arg = eq != std::string_view::npos;
        arg = has_arg ? tok.text.substr(eq + 1) : std::string_view{};
        if (std::find(given.begin(), given.end(), attr) != given.end()) {
            error(line_no, tok.column, "duplicate attribute " + quoted(attr),
                  "each attribute once");
            return false;
        }
        given.push_back(attr);
        return true;
    }

    void attributes(int line_no, const TrackSpec* spec) {
        std::vector<std::string_view> given;
        int q_column = 0, dims_column = 0, shortest_column = 0, orientation_column = 0;
        for (std::size_t i = 2; i < tokens_.size(); ++i) {
            const Token& tok = tokens_[i];
            std::string_view attr, arg;
            bool has_arg = false;
            if (!take_attribute(line_no, tok, given, attr, arg, has_arg)) continue;
            if (attr == "dims" && has_arg) {
                dims_column = tok.column;
                if (!small_int(arg, 1, kMaxDims, track_.dims)) {
                    error(line_no, tok.column, "invalid dimension count " + quoted(arg),
                          "dims=1 .. dims=" + std::to_string(kMaxDims));
                    keys_usable_ = false;
                }
            } else if (attr == "q" && has_arg) {
                if (small_int(arg, 0, 15, track_.q)) {
                    q_column = tok.column;
                } else {
                    error(line_no, tok.column, "invalid Q format " + quoted(arg), "q=0 .. q=15");
                    keys_usable_ = false;
                }
            } else if (attr == "angle" && !has_arg) {
                track_.angle = true;
            } else if (attr == "orientation" && !has_arg) {
                track_.orientation = true;
                orientation_column = tok.column;
            } else if (attr == "shortest" && !has_arg) {
                track_.shortest = true;
                shortest_column = tok.column;
            } else if (attr == "interp" && has_arg) {
                if (!interp_from_name(arg, track_.default_interp))
                    error(line_no, tok.column, "unknown interpolation " + quoted(arg),
                          interp_name_list());
            } else if (attr == "rocket" && has_arg) {
                Interp kind{};
                if (interp_from_name(arg, kind) && rocket_kind_allowed(kind))
                    track_.rocket = kind;
                else
                    error(line_no, tok.column, "invalid Rocket kind " + quoted(arg),
                          "rocket=linear, catmull-rom, auto-clamped or tcb");
            } else if ((attr == "before" || attr == "after") && has_arg) {
                Extrapolation& e = attr == "before" ? track_.before : track_.after;
                if (arg == "hold")
                    e = Extrapolation::hold;
                else if (arg == "loop")
                    e = Extrapolation::loop;
                else
                    error(line_no, tok.column, "invalid extrapolation " + quoted(arg),
                          "hold or loop");
            } else {
                error(line_no, tok.column, "unknown track attribute " + quoted(tok.text),
                      "dims=N, q=N, angle, orientation, shortest, interp=KIND, rocket=KIND, "
                      "before=hold|loop or after=hold|loop");
            }
        }
        if (track_.angle && q_column != 0) {
            error(line_no, q_column, "an angle track has no Q format", "either q=N or angle");
            keys_usable_ = false;
        }
        if (track_.orientation)
            orientation_header(line_no, orientation_column, q_column, dims_column);
        if (track_.shortest && !track_.angle)
            error(line_no, shortest_column, "shortest without angle",
                  "shortest on angle tracks only");
        if (spec != nullptr && spec->dims != track_.dims)
            error(line_no, dims_column != 0 ? dims_column : tokens_[1].column,
                  "track '" + track_.name + "' has dims=" + std::to_string(track_.dims),
                  "dims=" + std::to_string(spec->dims) + " for this track");
        if (spec != nullptr && spec->angle != track_.angle)
            error(line_no, tokens_[1].column,
                  "track '" + track_.name + "' is " +
                      (track_.angle ? "an angle track" : "not an angle track"),
                  spec->angle ? "'angle' in its header" : "a q=N track");
        if (spec != nullptr && spec->orientation != track_.orientation)
            error(line_no, tokens_[1].column,
                  "track '" + track_.name + "' is " +
                      (track_.orientation ? "an orientation track" : "not an orientation track"),
                  spec->orientation ? "'orientation' in its header"
                                    : "no 'orientation' in its header");
    }

    // dims=4 and q=14 are implied; q= and angle contradict it.
    void orientation_header(int line_no, int column, int q_column, int dims_column) {
        if (q_column != 0)
            error(line_no, q_column, "an orientation track has no Q format",
                  "either q=N or orientation (always the Q14 quaternion)");
        if (track_.angle)
            error(line_no, column, "angle together with orientation",
                  "either angle or orientation");
        if (dims_column != 0 && track_.dims != kOrientationDims)
            error(line_no, dims_column, "an orientation track has dims=4",
                  "no dims= or dims=4 with orientation");
        if (q_column != 0 || track_.angle || (dims_column != 0 && track_.dims != kOrientationDims))
            keys_usable_ = false;
        track_.dims = kOrientationDims;
        track_.q = kOrientationQ;
        for (const Token& tok : tokens_)
            if (tok.text.substr(0, 7) == "interp=" && !orientation_interp(track_.default_interp))
                error(line_no, tok.column,
                      "interpolation " + quoted(tok.text.substr(7)) + " on an orientation track",
                      "interp=" + orientation_interp_list());
    }

    static bool small_int(std::string_view s, int lo, int hi, int& out) {
        if (s.empty() || s.size() > 3) return false;
        int v = 0;
        for (char c : s) {
            if (c < '0' || c > '9') return false;
            v = v * 10 + (c - '0');
        }
        if (v < lo || v > hi) return false;
        out = v;
        return true;
    }

    // ---- keys ------------------------------------------------------------

    // A number in the track's value units into raw; reports and returns false
    // on malformed input or a value outside [lo, hi] raw.
    bool number(int line_no, const Token& tok, DecimalScale scale, std::int64_t lo, std::int64_t hi,
                const std::string& what, std::int64_t& raw, const std::string& context = "range",
                const std::string& unit = "", bool exact_range = false) {
        if (not_a_number(tok.text)) {
            error(line_no, tok.column, quoted(tok.text) + " is not a number",
                  "a decimal number like -12.5");
            return false;
        }
        const DecimalResult r = parse_decimal(tok.text, scale);
        if (r.status == DecimalStatus::malformed) {
            error(line_no, tok.column, "malformed number " + quoted(tok.text),
                  "a decimal number like -12.5");
            return false;
        }
        if (r.status == DecimalStatus::too_long) {
            error(line_no, tok.column,
                  "number " + quoted(tok.text) + " has " +
                      std::to_string(parse_decimal_parts(tok.text).significant) +
                      " significant digits",
                  "at most " + std::to_string(kMaxDecimalDigits) + " significant digits");
            return false;
        }
        if (r.status == DecimalStatus::too_precise) {
            error(line_no, tok.column,
                  "number " + quoted(tok.text) + " has " +
                      std::to_string(parse_decimal_parts(tok.text).frac_digits) +
                      " digits after the point",
                  "at most " + std::to_string(kMaxFractionDigits) +
                      " (the smallest step of any track is 1/32768; write 0 for less)");
            return false;
        }
        // exact_range: the written value itself must be within [lo, hi], not
        // just its rounding (tension=1.0001 is out of -1 .. 1).
        const bool above = r.raw > hi || (exact_range && r.raw == hi && r.residue > 0);
        const bool below = r.raw < lo || (exact_range && r.raw == lo && r.residue < 0);
        if (above || below) {
            error(line_no, tok.column, what + " " + quoted(tok.text) + " out of " + context,
                  format_decimal(lo, scale) + " .. " + format_decimal(hi, scale) + unit);
            return false;
        }
        raw = r.raw;
        return true;
    }

    // ---- the timeline -------------------------------------------------

    // `timeline fps=50 bpm=X rows_per_beat=X`, once, before the first track.
    void timeline(int line_no) {
        if (timeline_line_ != 0 || track_count_ > 0) {
            error(line_no, tokens_[0].column,
                  timeline_line_ != 0 ? "second timeline line (the first is on line " +
                                            std::to_string(timeline_line_) + ")"
                                      : "timeline line after a track",
                  "one timeline line, before the first track");
            return;
        }
        timeline_line_ = line_no;
        std::vector<std::string_view> given;
        for (std::size_t i = 1; i < tokens_.size(); ++i) {
            const Token& tok = tokens_[i];
            std::string_view attr, arg;
            bool has_arg = false;
            if (!take_attribute(line_no, tok, given, attr, arg, has_arg)) continue;
            if (has_arg && attr == "fps") {
                if (arg != "50")
                    error(line_no, tok.column,
                          "fps " + quoted(arg) +
                              " is not supported: knot's demo runs at 50 frames "
                              "per second",
                          "fps=50");
            } else if (has_arg && attr == "bpm") {
                if (!parse_bpm(arg, timeline_.bpm))
                    error(line_no, tok.column, "invalid bpm " + quoted(arg),
                          "a bpm of 1 .. " + std::to_string(kMaxBpm) + " with at most " +
                              std::to_string(kTimelineDigits) + " decimals, like bpm=127.5");
            } else if (has_arg && attr == "rows_per_beat") {
                if (!parse_rows_per_beat(arg, timeline_.rows_per_beat))
                    error(line_no, tok.column, "invalid rows_per_beat " + quoted(arg),
                          "0.001 .. " + std::to_string(kMaxRowsPerBeat) + " with at most " +
                              std::to_string(kTimelineDigits) + " decimals, like rows_per_beat=8");
            } else {
                error(line_no, tok.column, "unknown timeline attribute " + quoted(tok.text),
                      "fps=50, bpm=X or rows_per_beat=X");
            }
        }
    }

    std::string timeline_words() const {
        return std::string("at ") + format_ratio(timeline_.bpm) + " bpm, " +
               format_ratio(timeline_.rows_per_beat) + " rows a beat";
    }

    bool frame(int line_no, const Token& tok, Frame& out, TimeUnit& unit) {
        const std::string expected =
            "a frame like 150, seconds like 3.5s, beats like b12.5 or rows like r96";
        const TimeResult r = parse_time(tok.text, timeline_);
        using S = TimeResult::Status;
        if (r.status == S::malformed) {
            error(line_no, tok.column, "malformed time " + quoted(tok.text), expected);
            return false;
        }
        if (r.status == S::too_long || r.status == S::too_precise) {
            const bool digits = r.status == S::too_long;
            error(line_no, tok.column, "time " + quoted(tok.text) + " has too many digits",
                  "at most " +
                      (digits ? std::to_string(kMaxDecimalDigits) + " significant digits"
                              : std::to_string(kMaxFractionDigits) + " digits after the point"));
            return false;
        }
        if (r.status == S::off_grid) {
            const bool musical = r.unit == TimeUnit::beats || r.unit == TimeUnit::rows;
            error(line_no, tok.column,
                  "time " + quoted(tok.text) + " is not a whole frame: it falls between frames " +
                      std::to_string(r.below) + " and " + std::to_string(r.above) +
                      (musical ? " " + timeline_words() : ""),
                  "a time on a whole frame at 50 frames per second");
            return false;
        }
        if (r.status == S::out_of_range || r.frame < -kFrameLimit || r.frame > kFrameLimit) {
            error(line_no, tok.column,
                  "key frame " +
                      (r.status == S::ok ? std::to_string(r.frame) : std::string(tok.text)) +
                      " out of range",
                  "a frame within -" + std::to_string(kFrameLimit) + " .. " +
                      std::to_string(kFrameLimit));
            return false;
        }
        out = static_cast<Frame>(r.frame);
        unit = r.unit;
        return true;
    }

    void key(int line_no) {
        if (!open_) {
            error(line_no, tokens_[0].column, "key outside a track", "a 'track NAME' header first");
            return;
        }
        if (!keys_usable_) return; // the header's dims or Q format is unknown
        if (static_cast<int>(track_.keys.size()) >= kMaxKeysPerTrack ||
            total_keys_ >= kMaxTotalKeys) {
            if (!too_many_reported_)
                error(line_no, 1, "too many keys",
                      "at most " + std::to_string(kMaxKeysPerTrack) + " keys a track and " +
                          std::to_string(kMaxTotalKeys) + " in a file");
            too_many_reported_ = true;
            return;
        }
        const std::size_t errors_before = result_.diagnostics.size();
        Key k;
        k.line = line_no;
        k.column = tokens_[0].column;
        k.interp = track_.default_interp;
        // Order is checked against the previous key line whose time was
        // readable, even if that key had other errors.
        if (frame(line_no, tokens_[0], k.frame, k.unit)) {
            if (has_last_frame_ && k.frame <= last_frame_)
                error(line_no, tokens_[0].column,
                      "key frame " + std::to_string(k.frame) + " is not after the previous key",
                      "a frame greater than " + std::to_string(last_frame_));
            else
                last_frame_ = k.frame, has_last_frame_ = true;
        }

        std::size_t i = 1;
        if (track_.orientation)
            i = orientation_values(line_no, k);
        else
            i = plain_values(line_no, k);
        key_tail(line_no, k, i);
        if (result_.diagnostics.size() == errors_before) {
            track_.keys.push_back(k);
            ++total_keys_;
        }
    }

    // The values of a plain or angle key; returns the index of the token after them.
    std::size_t plain_values(int line_no, Key& k) {
        const DecimalScale scale = value_scale(track_);
        const std::int64_t lo = track_.angle ? -kAngleLimit : kValueMin;
        const std::int64_t hi = track_.angle ? kAngleLimit : kValueMax;
        const std::size_t dims = static_cast<std::size_t>(track_.dims);
        std::size_t i = 1;
        while (i < tokens_.size() && number_like(tokens_[i].text))
            ++i;
        const std::size_t nvalues = i - 1;
        // A value that is no number ("0 abc", a digit of another script) is
        // that, not too few values and then an unknown interpolation.
        Interp ignored{};
        if (nvalues < dims && i < tokens_.size() &&
            tokens_[i].text.find('=') == std::string_view::npos &&
            !interp_from_name(tokens_[i].text, ignored)) {
            error(line_no, tokens_[i].column, "malformed number " + quoted(tokens_[i].text),
                  "a decimal number like -12.5");
            return tokens_.size();
        }
        for (std::size_t v = 0; v < nvalues && v < dims; ++v) {
            std::int64_t raw = 0;
            if (number(line_no, tokens_[1 + v], scale, lo, hi, track_.angle ? "angle" : "value",
                       raw, range_context(), track_.angle ? " degrees" : ""))
                k.value[v] = static_cast<std::int32_t>(raw);
        }
        if (nvalues != dims)
            error(line_no, nvalues > dims ? tokens_[1 + dims].column : column_of(i),
                  "key has " + std::to_string(nvalues) + (nvalues == 1 ? " value" : " values"),
                  std::to_string(dims) + (dims == 1 ? " value" : " values") +
                      ", one per dimension");
        return i;
    }

    // "yaw pitch roll" in degrees, or "axis X Y Z ANGLE" (orientation.hpp).
    std::size_t orientation_values(int line_no, Key& k) {
        std::size_t i = 1;
        k.form = KeyForm::euler;
        if (i < tokens_.size() && tokens_[i].text == "axis") k.form = KeyForm::axis_angle, ++i;
        const std::size_t first = i;
        while (i < tokens_.size() && looks_numeric(tokens_[i].text))
            ++i;
        const std::size_t count = i - first;
        const auto wanted = static_cast<std::size_t>(orientation_numbers(k.form));
        const bool axis = k.form == KeyForm::axis_angle;
        const std::string expected =
            axis ? "4 numbers after 'axis': the axis X Y Z and the angle in degrees"
                 : "3 angles in degrees: yaw pitch roll, or 'axis X Y Z ANGLE'";
        if (count != wanted) {
            Interp ignored{};
            const bool word = count < wanted && i < tokens_.size() &&
                              tokens_[i].text.find('=') == std::string_view::npos &&
                              !interp_from_name(tokens_[i].text, ignored) &&
                              tokens_[i].text != "long";
            if (word)
                error(line_no, tokens_[i].column, "malformed number " + quoted(tokens_[i].text),
                      expected);
            else
                error(line_no, count > wanted ? tokens_[first + wanted].column : column_of(i),
                      "orientation key has " + std::to_string(count) +
                          (count == 1 ? " number" : " numbers"),
                      expected);
            return tokens_.size();
        }
        for (std::size_t v = 0; v < count; ++v) {
            const bool angle = !axis || v == 3;
            std::int64_t raw = 0;
            if (number(line_no, tokens_[first + v], angle ? kDegrees : DecimalScale{kAxisOne, 1},
                       angle ? -kOrientationAngleLimit : -kAxisLimit,
                       angle ? kOrientationAngleLimit : kAxisLimit,
                       angle ? "angle" : "axis component", raw, "range", angle ? " degrees" : ""))
                k.value[v] = static_cast<std::int32_t>(raw);
            else
                return tokens_.size();
        }
        if (const KeyProblem p = orientation_key_problem(k); !p.message.empty())
            error(line_no, tokens_[first + static_cast<std::size_t>(std::max(p.number, 0))].column,
                  p.message, p.expected);
        return i;
    }

    // What follows the values: [KIND [NUMBERS...]] [long] [tension=X] ...
    void key_tail(int line_no, Key& k, std::size_t i) {
        if (i < tokens_.size() && tokens_[i].text.find('=') == std::string_view::npos &&
            !(track_.orientation && tokens_[i].text == "long")) {
            if (!interp_from_name(tokens_[i].text, k.interp)) {
                error(line_no, tokens_[i].column,
                      "unknown interpolation " + quoted(tokens_[i].text), interp_name_list());
                i = tokens_.size();
            } else if (track_.orientation && !orientation_interp(k.interp)) {
                error(line_no, tokens_[i].column,
                      "interpolation " + quoted(tokens_[i].text) + " on an orientation track",
                      orientation_interp_list());
                i = tokens_.size();
            } else {
                ++i;
                i = tangents(line_no, k, i);
            }
        }
        tcb_params(line_no, k, i);
    }

    // "the 16-bit range for q=8"; angle keys are 32-bit, so just "range".
    std::string range_context() const {
        return track_.angle ? "range" : "the 16-bit range for " + q_text(track_);
    }

    int column_of(std::size_t token) const {
        return token < tokens_.size() ? tokens_[token].column : end_column_;
    }

    // Kinds that take numbers (tangents or handles): nothing (all zero) or
    // 2 x dims numbers.
    std::size_t tangents(int line_no, Key& k, std::size_t i) {
        std::size_t j = i;
        while (j < tokens_.size() && number_like(tokens_[j].text))
            ++j;
        const std::size_t count = j - i;
        if (count == 0) return j;
        const std::size_t dims = static_cast<std::size_t>(track_.dims);
        const KeyNumbers numbers = interp_info(k.interp).numbers;
        const bool hermite = numbers == KeyNumbers::tangents;
        if (numbers == KeyNumbers::none) {
            error(line_no, tokens_[i].column,
                  "unexpected number " + quoted(tokens_[i].text) + " after '" +
                      interp_name(k.interp) + "'",
                  "numbers after " + interp_numbers_list() + " only");
            return j;
        }
        if (count != 2 * dims) {
            const std::string d = std::to_string(dims);
            error(line_no, tokens_[i].column,
                  std::string(interp_name(k.interp)) + " key has " + std::to_string(count) +
                      (hermite ? " tangent" : " handle") + (count == 1 ? " number" : " numbers"),
                  "none or " + std::to_string(2 * dims) + ": " + d +
                      (hermite ? (dims == 1 ? " tangent" : " tangents") +
                                     std::string(" leaving this key, then ") + d +
                                     " arriving at the next"
                               : (dims == 1 ? " handle offset" : " handle offsets") +
                                     std::string(" from this key, then ") + d + " from the next"));
            return j;
        }
        for (std::size_t n = 0; n < count; ++n) {
            std::int64_t raw = 0;
            if (number(line_no, tokens_[i + n], value_scale(track_), kValueMin, kValueMax,
                       hermite ? "tangent" : "handle offset", raw,
                       track_.angle ? "the 16-bit range" : range_context(),
                       track_.angle ? " degrees" : ""))
                (n < dims ? k.tangent_out : k.tangent_in)[n % dims] =
                    static_cast<std::int32_t>(raw);
        }
        return j;
    }

    void tcb_params(int line_no, Key& k, std::size_t i) {
        bool given[3] = {false, false, false};
        for (; i < tokens_.size(); ++i) {
            const Token& tok = tokens_[i];
            const std::size_t eq = tok.text.find('=');
            const std::string_view name = tok.text.substr(0, eq);
            if (track_.orientation && tok.text == "long") {
                if (k.long_way) error(line_no, tok.column, "duplicate long", "long once");
                k.long_way = true;
                continue;
            }
            const int which = name == "tension"      ? 0
                              : name == "continuity" ? 1
                              : name == "bias"       ? 2
                                                     : -1;
            if (which < 0 || eq == std::string_view::npos) {
                error(line_no, tok.column, "unexpected " + quoted(tok.text),
                      "tension=X, continuity=X or bias=X after the values and interpolation");
                continue;
            }
            if (given[which]) {
                error(line_no, tok.column, "duplicate " + std::string(name),
                      "each tcb parameter once");
                continue;
            }
            given[which] = true;
            const Token arg{tok.text.substr(eq + 1), tok.column + static_cast<int>(eq) + 1};
            std::int64_t raw = 0;
            if (number(line_no, arg, kTcbScale, -kTcbOne, kTcbOne, std::string(name), raw, "range",
                       "", true))
                (which == 0   ? k.tcb.tension
                 : which == 1 ? k.tcb.continuity
                              : k.tcb.bias) = static_cast<std::int32_t>(raw);
        }
    }

    std::string_view text_;
    const std::string& file_;
    const std::vector<TrackSpec>* schema_;
    MissingTracks missing_;
    ParsedTracks result_;
    std::vector<Token> tokens_;
    int end_column_ = 1;
    int last_line_ = 1;
    bool stopped_ = false;

    Track track_;
    bool open_ = false;
    bool failed_ = false;
    bool keys_usable_ = true;
    bool too_many_reported_ = false;
    bool has_last_frame_ = false;
    Frame last_frame_ = 0;
    int header_line_ = 0;
    int timeline_line_ = 0;
    Timeline timeline_;
    int track_count_ = 0;
    int total_keys_ = 0;
    std::vector<std::string> seen_;
    std::vector<int> seen_lines_;
};

// An orientation key as it was written: "yaw pitch roll" or "axis X Y Z ANGLE".
template <class Word> void orientation_row(const Key& k, const Word& word) {
    const bool axis = k.form == KeyForm::axis_angle;
    if (axis) word("axis");
    for (int v = 0; v < orientation_numbers(k.form); ++v)
        word(format_decimal(k.value[static_cast<std::size_t>(v)],
                            !axis || v == 3 ? kDegrees : DecimalScale{kAxisOne, 1}));
}

bool any_nonzero(const TrackValue& v, int dims) {
    return std::any_of(v.begin(), v.begin() + dims, [](std::int32_t x) { return x != 0; });
}

} // namespace

std::string Diagnostic::text() const {
    return shown_path(file) + ":" + std::to_string(line) + ":" + std::to_string(column) +
           ": error: " + one_line(message) + " (expected " + one_line(expected) + ")";
}

ParsedTracks parse_track_file(std::string_view text, const std::string& filename,
                              const std::vector<TrackSpec>* schema, MissingTracks missing) {
    return Parser(text, filename, schema, missing).run();
}

std::string format_value(const Track& track, std::int64_t raw) {
    return format_decimal(raw, value_scale(track));
}

std::string write_track_file(const TrackSet& set) {
    // Built with appends only (GCC 12 warns falsely on "literal" + std::string).
    std::string out = "# knot track file (format: docs/tracks.md)\n";
    if (!(set.timeline == Timeline{})) {
        out += "timeline ";
        out += timeline_text(set.timeline);
        out += '\n';
    }
    const auto word = [&out](std::string_view w) {
        out += ' ';
        out += w;
    };
    for (const Track& t : set.tracks) {
        const int dims = std::clamp(t.dims, 1, kMaxDims);
        const auto row = [&](const TrackValue& v) {
            for (int d = 0; d < dims; ++d)
                word(format_value(t, v[static_cast<std::size_t>(d)]));
        };
        const auto param = [&](const char* name, std::int32_t v) {
            if (v == 0) return;
            word(name);
            out += format_decimal(v, kTcbScale);
        };
        out += "\ntrack ";
        out += t.name;
        word("dims=" + std::to_string(dims));
        word(q_text(t));
        if (t.shortest) word("shortest");
        word("interp=");
        out += interp_name(t.default_interp);
        if (t.rocket != Interp::auto_clamped) {
            word("rocket=");
            out += interp_name(t.rocket);
        }
        if (t.before == Extrapolation::loop) word("before=loop");
        if (t.after == Extrapolation::loop) word("after=loop");
        out += '\n';
        for (const Key& k : t.keys) {
            out += "  ";
            out += format_time(k.frame, k.unit, set.timeline);
            if (t.orientation)
                orientation_row(k, word);
            else
                row(k.value);
            const bool numbers = interp_info(k.interp).numbers != KeyNumbers::none;
            const bool tangents =
                numbers && (any_nonzero(k.tangent_out, dims) || any_nonzero(k.tangent_in, dims));
            if (k.interp != t.default_interp || tangents) word(interp_name(k.interp));
            if (tangents) {
                row(k.tangent_out);
                row(k.tangent_in);
            }
            if (t.orientation && k.long_way) word("long");
            param("tension=", k.tcb.tension);
            param("continuity=", k.tcb.continuity);
            param("bias=", k.tcb.bias);
            out += '\n';
        }
    }
    return out;
}

} // namespace knot
