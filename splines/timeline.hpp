// The musical timeline of a track file: frames per second, beats per minute
// and rows per beat, as exact fractions, and the conversions between frames,
// seconds, beats and rows that key times, the player's HUD and the Rocket code
// share. No floating point: a beat lands on a frame or it does not.
#pragma once

#include "splines/fixed.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace knot {

// An exact fraction num / den, den > 0, in lowest terms.
struct Ratio {
    std::int64_t num = 0;
    std::int64_t den = 1;
    friend bool operator==(const Ratio&, const Ratio&) = default;
};

// Limits of a `timeline` line: bpm in 1..1000, rows_per_beat in 0.001..256,
// each with at most kTimelineDigits digits after the point.
inline constexpr int kTimelineDigits = 3;
inline constexpr std::int64_t kMaxBpm = 1000;
inline constexpr std::int64_t kMaxRowsPerBeat = 256;

struct Timeline {
    int fps = kFramesPerSecond; // this demo runs at 50 frames per second, always
    Ratio bpm{125, 1};
    Ratio rows_per_beat{8, 1};
    friend bool operator==(const Timeline&, const Timeline&) = default;
};

// Frames a beat lasts: fps * 60 / bpm (24 at 125 bpm); a row: that / rows_per_beat (3).
Ratio frames_per_beat(const Timeline& tl);
Ratio frames_per_row(const Timeline& tl);

// The frame of row r: round(r * fps / rows_per_second), rows_per_second =
// bpm * rows_per_beat / 60, halves up (the rounding of everything in knot).
std::int64_t row_to_frame(const Timeline& tl, std::int64_t row);
// The last row whose row_to_frame is at or before frame f (the row the
// player is on), so row_to_frame(frame_to_row(f)) <= f < row_to_frame(that + 1).
std::int64_t frame_to_row(const Timeline& tl, std::int64_t frame);
// The exact beat of frame f: f * bpm / (fps * 60), for the HUD (floor it for
// the whole beat).
Ratio frame_to_beat(const Timeline& tl, std::int64_t frame);

// The unit a key time was written in (kept so a written file keeps it).
enum class TimeUnit : std::uint8_t { frames, seconds, beats, rows };

// A key time token: `150` (frames), `3.5s` (seconds), `b12.5` (beats), `r96`
// (rows). Each must land exactly on a whole frame.
struct TimeResult {
    enum class Status {
        ok,
        malformed,
        too_long,    // more than kMaxDecimalDigits significant digits
        too_precise, // more than kMaxFractionDigits after the point
        off_grid,
        out_of_range
    } status = Status::malformed;
    std::int64_t frame = 0;            // ok (within +-2^25 is checked by the caller)
    TimeUnit unit = TimeUnit::frames;  // ok, off_grid
    std::int64_t below = 0, above = 0; // off_grid: the two nearest frames
};
TimeResult parse_time(std::string_view text, const Timeline& tl);

// The frame written in `unit` when it is exactly expressible there (a whole
// row, a decimal of at most 14 digits of seconds or beats), else in frames.
std::string format_time(std::int64_t frame, TimeUnit unit, const Timeline& tl);

// Parsing a `timeline` line's values: "125", "127.5". Returns false with a
// reason when out of the limits above.
bool parse_bpm(std::string_view text, Ratio& out);
bool parse_rows_per_beat(std::string_view text, Ratio& out);
// The shortest decimal of a ratio written by a timeline line (den divides 10^3).
std::string format_ratio(const Ratio& r);

// "fps=50 bpm=125 rows_per_beat=8", the text of a timeline line after the word.
std::string timeline_text(const Timeline& tl);

} // namespace knot
