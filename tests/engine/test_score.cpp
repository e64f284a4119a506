// The score format: what a score means (hand-computed rows, notes and
// lengths) and its errors, each with the exact FILE:LINE:COL text.
#include "engine/score.hpp"

#include <doctest/doctest.h>

#include <string>
#include <utility>

using namespace knot::synth;

namespace {
std::string first_error(const std::string& text) {
    const ParsedScore p = parse_score(text, "t.score");
    return p.diagnostics.empty() ? "" : p.diagnostics.front().text();
}
} // namespace

TEST_CASE("score: a small score parses to the notes it says") {
    const ParsedScore p = parse_score(R"(# a comment
song bpm=120 rows_per_beat=4 volume=0.5
echo rows=3 feedback=0.25 taps=2
instrument lead wave=square pw=0.25 cutoff=1200 resonance=lead.res attack=10
  decay=20 sustain=0.5 release=30 pan=-0.5 echo=0.3 arp=0,4,7 oneshot
pattern p1 lead step=2
  c4 - e4 .  f#3+a3@9 eb5@3   # a chord, then a soft note
section title
  p1 p1
)",
                                      "t.score");
    REQUIRE(p.ok());
    const Score& s = p.score;
    CHECK(s.bpm_milli == 120000);
    CHECK(s.rows_per_beat_milli == 4000);
    CHECK(s.volume.value == 16384);
    CHECK(s.echo_rows == 3);
    CHECK(s.echo_feedback == 8192);
    CHECK(s.echo_taps == 2);
    REQUIRE(s.instruments.size() == 1);
    const Instrument& in = s.instruments[0];
    CHECK(in.wave == Wave::square);
    CHECK(in.pulse_width.value == 8192);
    CHECK(in.cutoff.value == 1200);
    CHECK(in.resonance.track == "lead.res");
    CHECK(in.resonance.line == 4);
    CHECK(in.resonance.column == 59);
    CHECK(in.attack_ms == 10);
    CHECK(in.decay_ms == 20);
    CHECK(in.sustain == 16384);
    CHECK(in.release_ms == 30);
    CHECK(in.pan == -16384);
    CHECK(in.echo == 9830); // 0.3 * 32768 = 9830.4
    CHECK(in.arp == std::vector<std::int32_t>{0, 4, 7});
    CHECK(in.oneshot);
    REQUIRE(s.patterns.size() == 1);
    const Pattern& pat = s.patterns[0];
    CHECK(pat.step == 2);
    CHECK(pat.rows == 12); // 6 tokens of 2 rows
    REQUIRE(pat.notes.size() == 4);
    CHECK(pat.notes[0].row == 0);
    CHECK(pat.notes[0].rows == 4); // c4 held by '-'
    CHECK(pat.notes[0].midi[0] == 60);
    CHECK(pat.notes[1].row == 4);
    CHECK(pat.notes[1].midi[0] == 64);
    CHECK(pat.notes[2].row == 8);
    CHECK(pat.notes[2].count == 2);
    CHECK(pat.notes[2].midi[0] == 54); // f#3
    CHECK(pat.notes[2].midi[1] == 57); // a3
    CHECK(pat.notes[2].velocity == 32768);
    CHECK(pat.notes[3].midi[0] == 75);     // eb5
    CHECK(pat.notes[3].velocity == 10922); // 3/9
    REQUIRE(s.sections.size() == 1);
    CHECK(s.sections[0].scene == "title");
    CHECK(s.sections[0].lanes == std::vector<std::vector<int>>{{0, 0}});
}

TEST_CASE("score: rows in samples") {
    Score s; // 125 bpm, 8 rows a beat: 48000 * 60 / 1000 = 2880 samples, 3 video frames
    CHECK(row_sample(s, 1) == 2880);
    CHECK(row_sample(s, 1000) == 2880000);
    s.bpm_milli = 130000; // 2769.23 samples a row
    CHECK(row_sample(s, 1) == 2769);
    CHECK(row_sample(s, 13) == 36000); // 13 * 2880000000000 / (130000 * 8000) exactly
    s.rows_per_beat_milli = 4500;
    CHECK(row_sample(s, 3) == 14769); // floor(3 * 4923.0769)
}

TEST_CASE("score: errors name the file, line and column") {
    const std::pair<std::string, std::string> cases[] = {
        {"song bpm=5\n",
         "t.score:1:10: error: bad value '5' (expected a tempo 20..999 (beats per minute))"},
        {"\n  tempo 3\n", "t.score:2:3: error: unknown line start 'tempo' "
                          "(expected song, echo, instrument, pattern or section)"},
        {"instrument a wave=sawtooth\n",
         "t.score:1:19: error: bad value 'sawtooth' (expected saw, square, triangle, sine or "
         "noise)"},
        {"instrument a colour=3\n",
         "t.score:1:14: error: unknown attribute 'colour' (expected an instrument attribute "
         "(docs/score.md))"},
        {"instrument a cutoff=9000\n",
         "t.score:1:21: error: bad value '9000' (expected a frequency 20..8000 (Hz))"},
        {"instrument a\ninstrument a\n",
         "t.score:2:12: error: instrument 'a' is defined twice (expected a new name (the first is "
         "on line 1))"},
        {"pattern p nobody\n",
         "t.score:1:11: error: unknown instrument 'nobody' (expected an instrument defined above)"},
        {"instrument a\npattern p a\n  c4 h4\n",
         "t.score:3:6: error: bad note 'h4' (expected a note such as c4, f#3 or eb5, a chord "
         "c4+e4+g4, '-' (hold) or '.' (rest))"},
        {"instrument a\npattern p a\n  c4@0\n",
         "t.score:3:6: error: bad velocity '0' (expected 1..9)"},
        {"instrument a\npattern p a\n  c4+e4+x\n",
         "t.score:3:9: error: bad note 'x' (expected a note such as c4, f#3 or eb5, a chord "
         "c4+e4+g4, '-' (hold) or '.' (rest))"},
        {"instrument a\npattern p a\nsection x\n",
         "t.score:2:9: error: pattern 'p' has no steps (expected notes, '-' or '.' on the lines "
         "after it)"},
        {"section x\n  nothing\n",
         "t.score:2:3: error: unknown pattern 'nothing' (expected a pattern defined above)"},
        {"instrument a arp=1,99\n",
         "t.score:1:20: error: bad value '99' (expected semitones -24..24, comma-separated)"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.first);
        CHECK(first_error(c.first) == c.second);
    }
    CHECK(first_error(std::string(5000, ' ') + "\n") ==
          "t.score:1:1: error: line is 5000 characters long (expected at most 4096)");
    CHECK(first_error("instrument a\npattern p a\n  b#9\n") != ""); // above MIDI 131
    CHECK(first_error("instrument a\npattern p a\n  b9 c0 cb1\n") == "");
}

TEST_CASE("score: every error is reported, up to the cap") {
    std::string text;
    for (int i = 0; i < 150; ++i)
        text += "nonsense\n";
    const ParsedScore p = parse_score(text, "t.score");
    CHECK(p.diagnostics.size() == 100);
    CHECK(p.diagnostics[99].line == 100);
}
