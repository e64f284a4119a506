// The score parser (docs/score.md): a line at a time, every problem collected
// as FILE:LINE:COL: error: WHAT (expected ...). Attribute values go through
// parse_decimal, so a score means the same integers on every machine.
#include "engine/score.hpp"

#include "splines/decimal.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>

namespace knot::synth {

namespace {

constexpr std::size_t kMaxLine = 4096;
constexpr int kMaxErrors = 100;

struct Token {
    std::string_view text;
    int column = 0;
};

std::vector<Token> split(std::string_view line) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
        if (i >= line.size() || line[i] == '#') break;
        const std::size_t start = i;
        // '#' starts a comment only at the start of a token: f#3 is a note.
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
            ++i;
        out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return out;
}

bool valid_name(std::string_view s) {
    if (s.empty() || s.size() > 64) return false;
    const auto alpha = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    if (!alpha(s[0])) return false;
    return std::all_of(s.begin(), s.end(), [&](char c) {
        return alpha(c) || (c >= '0' && c <= '9') || c == '.' || c == '-';
    });
}

// What a number attribute means: its scale (raw = real * num) and range (raw).
struct NumberKind {
    std::int64_t scale;
    std::int64_t lo, hi;
    const char* expected;
};
constexpr NumberKind kLevel{kQ15, 0, kQ15, "a number 0..1"};
constexpr NumberKind kPan{kQ15, -kQ15, kQ15, "a number -1..1"};
constexpr NumberKind kHz{1, kMinCutoffHz, kMaxCutoffHz, "a frequency 20..8000 (Hz)"};
constexpr NumberKind kEnvHz{1, -8000, 8000, "a frequency -8000..8000 (Hz)"};
constexpr NumberKind kMs{1, 0, 60000, "milliseconds 0..60000"};
constexpr NumberKind kDetune{kQ15, 0, kQ15 / 10, "a number 0..0.1"};
constexpr NumberKind kSweep{256, 256, 256 * 16, "a pitch multiple 1..16"};

class Parser {
  public:
    Parser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    ParsedScore run() {
        std::size_t pos = 0;
        int line_no = 0;
        while (pos <= text_.size() && out_.diagnostics.size() < kMaxErrors) {
            const std::size_t end = std::min(text_.find('\n', pos), text_.size());
            ++line_no;
            line_ = line_no;
            const std::string_view line = text_.substr(pos, end - pos);
            if (line.size() > kMaxLine)
                error(1, "line is " + std::to_string(line.size()) + " characters long",
                      "at most " + std::to_string(kMaxLine));
            else
                parse_line(split(line));
            if (end >= text_.size()) break;
            pos = end + 1;
        }
        if (out_.diagnostics.size() > kMaxErrors) out_.diagnostics.resize(kMaxErrors);
        finish_pattern();
        return std::move(out_);
    }

  private:
    enum class Block { none, instrument, pattern, section };

    void error(int column, std::string message, std::string expected) {
        out_.diagnostics.push_back({file_, line_, column, std::move(message), std::move(expected)});
    }

    void parse_line(const std::vector<Token>& t) {
        if (t.empty()) return;
        const std::string_view head = t[0].text;
        if (head == "song" || head == "echo" || head == "instrument" || head == "pattern" ||
            head == "section") {
            finish_pattern();
            block_ = Block::none;
            if (head == "song")
                parse_attributes(t, 1,
                                 [this](const Token& k, const Token& v, std::string_view key) {
                                     return song_attribute(k, v, key);
                                 });
            else if (head == "echo")
                parse_attributes(t, 1,
                                 [this](const Token& k, const Token& v, std::string_view key) {
                                     return echo_attribute(k, v, key);
                                 });
            else if (head == "instrument")
                start_instrument(t);
            else if (head == "pattern")
                start_pattern(t);
            else
                start_section(t);
            return;
        }
        switch (block_) {
        case Block::instrument:
            parse_attributes(t, 0, [this](const Token& k, const Token& v, std::string_view key) {
                return instrument_attribute(k, v, key);
            });
            break;
        case Block::pattern:
            parse_notes(t);
            break;
        case Block::section:
            parse_lane(t);
            break;
        case Block::none:
            error(t[0].column, "unknown line start '" + std::string(head) + "'",
                  "song, echo, instrument, pattern or section");
        }
    }

    // KEY=VALUE or a bare flag (value empty) for tokens first..end.
    template <class Fn>
    void parse_attributes(const std::vector<Token>& t, std::size_t first, Fn&& fn) {
        for (std::size_t i = first; i < t.size(); ++i) {
            const std::size_t eq = t[i].text.find('=');
            const std::string_view key = t[i].text.substr(0, eq);
            Token value{eq == std::string_view::npos ? std::string_view{}
                                                     : t[i].text.substr(eq + 1),
                        t[i].column + static_cast<int>(eq == std::string_view::npos ? 0 : eq + 1)};
            if (!fn(t[i], value, key))
                error(t[i].column, "unknown attribute '" + std::string(key) + "'", expected_);
        }
    }

    bool number(const Token& v, const NumberKind& kind, std::int64_t& out) {
        const DecimalResult r = parse_decimal(v.text, {kind.scale, 1});
        if (r.status != DecimalStatus::ok || r.raw < kind.lo || r.raw > kind.hi) {
            error(v.column, "bad value '" + std::string(v.text) + "'", kind.expected);
            return false;
        }
        out = r.raw;
        return true;
    }
    template <class T> void set_number(const Token& v, const NumberKind& kind, T& field) {
        std::int64_t raw = 0;
        if (number(v, kind, raw)) field = static_cast<T>(raw);
    }
    void set_param(const Token& v, const NumberKind& kind, Param& p) {
        p.line = line_;
        p.column = v.column;
        if (!v.text.empty() &&
            ((v.text[0] >= 'a' && v.text[0] <= 'z') || (v.text[0] >= 'A' && v.text[0] <= 'Z'))) {
            if (!valid_name(v.text))
                error(v.column, "bad track name '" + std::string(v.text) + "'", "a track name");
            p.track = std::string(v.text);
            return;
        }
        p.track.clear();
        set_number(v, kind, p.value);
    }
    template <std::size_t N>
    void set_enum(const Token& v, const std::array<const char*, N>& names, auto& field,
                  const char* expected) {
        for (std::size_t i = 0; i < N; ++i)
            if (v.text == names[i]) {
                field = static_cast<std::remove_reference_t<decltype(field)>>(i);
                return;
            }
        error(v.column, "bad value '" + std::string(v.text) + "'", expected);
    }

    bool song_attribute(const Token&, const Token& v, std::string_view key) {
        expected_ = "bpm=, rows_per_beat= or volume=";
        if (key == "bpm")
            set_number(v, {1000, 20000, 999000, "a tempo 20..999 (beats per minute)"},
                       out_.score.bpm_milli);
        else if (key == "rows_per_beat")
            set_number(v, {1000, 1000, 64000, "a number 1..64"}, out_.score.rows_per_beat_milli);
        else if (key == "volume")
            set_param(v, {kQ15, 0, 2 * kQ15, "a number 0..2"}, out_.score.volume);
        else
            return false;
        return true;
    }
    bool echo_attribute(const Token&, const Token& v, std::string_view key) {
        expected_ = "rows=, feedback= or taps=";
        if (key == "rows")
            set_number(v, {1, 0, 256, "a whole number of rows 0..256"}, out_.score.echo_rows);
        else if (key == "feedback")
            set_number(v, {kQ15, 0, kQ15 * 9 / 10, "a number 0..0.9"}, out_.score.echo_feedback);
        else if (key == "taps")
            set_number(v, {1, 1, kMaxEchoTaps, "a whole number 1..8"}, out_.score.echo_taps);
        else
            return false;
        return true;
    }
    bool instrument_attribute(const Token& k, const Token& v, std::string_view key) {
        Instrument& in = out_.score.instruments.back();
        expected_ = "an instrument attribute (docs/score.md)";
        if (key == "wave")
            set_enum(v, kWaveNames, in.wave, "saw, square, triangle, sine or noise");
        else if (key == "filter")
            set_enum(v, kFilterNames, in.filter, "off, low, band or high");
        else if (key == "pw")
            set_param(v, kLevel, in.pulse_width);
        else if (key == "cutoff")
            set_param(v, kHz, in.cutoff);
        else if (key == "resonance")
            set_param(v, kLevel, in.resonance);
        else if (key == "volume")
            set_param(v, kLevel, in.volume);
        else if (key == "env_cutoff")
            set_number(v, kEnvHz, in.env_cutoff);
        else if (key == "detune")
            set_number(v, kDetune, in.detune);
        else if (key == "noise")
            set_number(v, kLevel, in.noise);
        else if (key == "attack")
            set_number(v, kMs, in.attack_ms);
        else if (key == "decay")
            set_number(v, kMs, in.decay_ms);
        else if (key == "sustain")
            set_number(v, kLevel, in.sustain);
        else if (key == "release")
            set_number(v, kMs, in.release_ms);
        else if (key == "sweep")
            set_number(v, kSweep, in.sweep);
        else if (key == "sweep_ms")
            set_number(v, kMs, in.sweep_ms);
        else if (key == "pan")
            set_number(v, kPan, in.pan);
        else if (key == "echo")
            set_number(v, kLevel, in.echo);
        else if (key == "arp_ms")
            set_number(v, {1, 1, 1000, "milliseconds 1..1000"}, in.arp_ms);
        else if (key == "arp")
            parse_arp(v, in);
        else if (key == "oneshot" && v.text.empty() && k.text.find('=') == std::string_view::npos)
            in.oneshot = true;
        else
            return false;
        return true;
    }
    void parse_arp(const Token& v, Instrument& in) {
        in.arp.clear();
        std::size_t pos = 0;
        while (true) {
            const std::size_t comma = std::min(v.text.find(',', pos), v.text.size());
            const Token part{v.text.substr(pos, comma - pos), v.column + static_cast<int>(pos)};
            std::int64_t s = 0;
            if (!number(part, {1, -24, 24, "semitones -24..24, comma-separated"}, s)) return;
            if (in.arp.size() >= 16) {
                error(part.column, "more than 16 arpeggio steps", "at most 16");
                return;
            }
            in.arp.push_back(static_cast<std::int32_t>(s));
            if (comma >= v.text.size()) return;
            pos = comma + 1;
        }
    }

    bool new_name(const Token& t, std::string_view what, auto& list) {
        if (!valid_name(t.text)) {
            error(t.column, "bad " + std::string(what) + " name '" + std::string(t.text) + "'",
                  "letters, digits, _ . -, starting with a letter or _");
            return false;
        }
        for (const auto& x : list)
            if (x.name == t.text) {
                error(t.column,
                      std::string(what) + " '" + std::string(t.text) + "' is defined twice",
                      "a new name (the first is on line " + std::to_string(x.line) + ")");
                return false;
            }
        return true;
    }

    void start_instrument(const std::vector<Token>& t) {
        if (t.size() < 2)
            return error(t[0].column + 9, "instrument without a name",
                         "instrument NAME ATTRIBUTES...");
        if (!new_name(t[1], "instrument", out_.score.instruments)) return;
        if (out_.score.instruments.size() >= kMaxInstruments)
            return error(t[1].column, "too many instruments",
                         "at most " + std::to_string(kMaxInstruments));
        Instrument in;
        in.name = std::string(t[1].text);
        in.line = line_;
        in.column = t[1].column;
        out_.score.instruments.push_back(std::move(in));
        block_ = Block::instrument;
        parse_attributes(t, 2, [this](const Token& k, const Token& v, std::string_view key) {
            return instrument_attribute(k, v, key);
        });
    }

    int find(std::string_view name, const auto& list) const {
        for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i].name == name) return static_cast<int>(i);
        return -1;
    }

    void start_pattern(const std::vector<Token>& t) {
        if (t.size() < 3)
            return error(t[0].column, "pattern needs a name and an instrument",
                         "pattern NAME INSTRUMENT [step=ROWS]");
        if (!new_name(t[1], "pattern", out_.score.patterns)) return;
        const int instrument = find(t[2].text, out_.score.instruments);
        if (instrument < 0)
            return error(t[2].column, "unknown instrument '" + std::string(t[2].text) + "'",
                         "an instrument defined above");
        if (out_.score.patterns.size() >= kMaxPatterns)
            return error(t[1].column, "too many patterns",
                         "at most " + std::to_string(kMaxPatterns));
        Pattern p;
        p.name = std::string(t[1].text);
        p.instrument = instrument;
        p.line = line_;
        p.column = t[1].column;
        for (std::size_t i = 3; i < t.size(); ++i) {
            if (t[i].text.substr(0, 5) != "step=") {
                error(t[i].column, "unknown attribute '" + std::string(t[i].text) + "'",
                      "step=ROWS");
                continue;
            }
            std::int64_t step = 1;
            if (number({t[i].text.substr(5), t[i].column + 5},
                       {1, 1, 64, "a whole number of rows 1..64"}, step))
                p.step = static_cast<int>(step);
        }
        out_.score.patterns.push_back(std::move(p));
        block_ = Block::pattern;
        tokens_ = 0;
        open_ = false;
    }

    // c4, c#4, db4 ... b9 -> MIDI 0..131; false when it is not a note.
    static bool note(std::string_view s, int& midi) {
        if (s.size() < 2) return false;
        static constexpr int kPitch[7] = {9, 11, 0, 2, 4, 5, 7}; // a b c d e f g
        if (s[0] < 'a' || s[0] > 'g') return false;
        int pc = kPitch[s[0] - 'a'];
        std::size_t i = 1;
        if (s[i] == '#')
            ++pc, ++i;
        else if (s[i] == 'b' && s.size() > 2)
            --pc, ++i;
        if (i + 1 != s.size() || s[i] < '0' || s[i] > '9') return false;
        midi = 12 * (s[i] - '0' + 1) + pc;
        return midi >= 0 && midi <= 131;
    }

    void parse_notes(const std::vector<Token>& t) {
        Pattern& p = out_.score.patterns.back();
        for (const Token& tok : t) {
            if (tokens_ >= kMaxPatternTokens) {
                error(tok.column, "pattern '" + p.name + "' is too long",
                      "at most " + std::to_string(kMaxPatternTokens) + " steps");
                return;
            }
            ++tokens_;
            const int row = p.rows;
            p.rows += p.step;
            if (tok.text == "-") {
                if (open_) p.notes.back().rows += p.step;
                continue;
            }
            open_ = false;
            if (tok.text == ".") continue;
            PatternNote n;
            n.row = row;
            n.rows = p.step;
            std::string_view body = tok.text;
            const std::size_t at = body.find('@');
            if (at != std::string_view::npos) {
                const std::string_view v = body.substr(at + 1);
                if (v.size() != 1 || v[0] < '1' || v[0] > '9') {
                    error(tok.column + static_cast<int>(at) + 1,
                          "bad velocity '" + std::string(v) + "'", "1..9");
                    continue;
                }
                n.velocity = kQ15 * (v[0] - '0') / 9;
                body = body.substr(0, at);
            }
            std::size_t pos = 0;
            bool good = true;
            while (good) {
                const std::size_t plus = std::min(body.find('+', pos), body.size());
                int midi = 0;
                if (!note(body.substr(pos, plus - pos), midi)) {
                    error(tok.column + static_cast<int>(pos),
                          "bad note '" + std::string(body.substr(pos, plus - pos)) + "'",
                          "a note such as c4, f#3 or eb5, a chord c4+e4+g4, '-' (hold) or '.' "
                          "(rest)");
                    good = false;
                } else if (n.count >= kMaxChord) {
                    error(tok.column + static_cast<int>(pos), "chord of more than 8 notes",
                          "at most 8");
                    good = false;
                } else {
                    n.midi[static_cast<std::size_t>(n.count++)] = static_cast<std::uint8_t>(midi);
                }
                if (plus >= body.size()) break;
                pos = plus + 1;
            }
            if (!good) continue;
            p.notes.push_back(n);
            open_ = true;
        }
    }

    void finish_pattern() {
        if (block_ == Block::pattern && out_.score.patterns.back().rows == 0) {
            const Pattern& p = out_.score.patterns.back();
            out_.diagnostics.push_back({file_, p.line, p.column,
                                        "pattern '" + p.name + "' has no steps",
                                        "notes, '-' or '.' on the lines after it"});
        }
        if (block_ == Block::pattern) block_ = Block::none;
    }

    void start_section(const std::vector<Token>& t) {
        if (t.size() != 2)
            return error(t[0].column, "section needs exactly one scene name",
                         "section SCENE (or section default)");
        if (!valid_name(t[1].text))
            return error(t[1].column, "bad scene name '" + std::string(t[1].text) + "'",
                         "a scene name");
        for (const Section& s : out_.score.sections)
            if (s.scene == t[1].text)
                return error(t[1].column, "section '" + s.scene + "' is defined twice",
                             "a new scene (the first is on line " + std::to_string(s.line) + ")");
        out_.score.sections.push_back({std::string(t[1].text), {}, line_, t[1].column});
        block_ = Block::section;
    }

    void parse_lane(const std::vector<Token>& t) {
        if (t.size() > kMaxLanePatterns)
            return error(t[kMaxLanePatterns].column,
                         "lane of more than " + std::to_string(kMaxLanePatterns) + " patterns",
                         "a shorter lane");
        std::vector<int> lane;
        for (const Token& tok : t) {
            const int p = find(tok.text, out_.score.patterns);
            if (p < 0) {
                error(tok.column, "unknown pattern '" + std::string(tok.text) + "'",
                      "a pattern defined above");
                return;
            }
            lane.push_back(p);
        }
        if (out_.score.sections.back().lanes.size() >= 64)
            return error(t[0].column, "more than 64 lanes in a section", "at most 64");
        out_.score.sections.back().lanes.push_back(std::move(lane));
    }

    std::string_view text_;
    std::string file_;
    ParsedScore out_;
    int line_ = 0;
    Block block_ = Block::none;
    int tokens_ = 0;
    bool open_ = false; // the last token was a note (a '-' holds it longer)
    std::string expected_;
};

} // namespace

ParsedScore parse_score(std::string_view text, const std::string& filename) {
    return Parser(text, filename).run();
}

std::int64_t row_sample(const Score& score, std::int64_t row) {
    // 48000 samples/s * 60 s/min * 10^6 (the two x1000s); row <= 2^20 keeps it in int64.
    constexpr std::int64_t kNumerator = std::int64_t{kSampleRate} * 60 * 1000000;
    return row * kNumerator / (score.bpm_milli * score.rows_per_beat_milli);
}

} // namespace knot::synth
