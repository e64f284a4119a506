// The song layout and the renderer: notes land on the samples the rows say,
// a square voice has the pitch and level worked out by hand, the echo repeats
// at its delay and gain, tracks drive parameters, and any frame rendered after
// a seek is the same as when played in order.
#include "engine/synth.hpp"

#include "splines/track_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace knot::synth;

namespace {

Score score_of(const std::string& text) {
    const ParsedScore p = parse_score(text, "t.score");
    for (const auto& d : p.diagnostics)
        FAIL(d.text());
    return p.score;
}

knot::TrackSet tracks_of(const std::string& text) {
    const knot::ParsedTracks p = knot::parse_track_file(text, "t.tracks");
    for (const auto& d : p.diagnostics)
        FAIL(d.text());
    return p.set;
}

std::vector<std::int16_t> render(Renderer& r, knot::Frame from, knot::Frame to) {
    std::vector<std::int16_t> out(static_cast<std::size_t>(to - from + 1) * kFrameValues);
    for (knot::Frame f = from; f <= to; ++f)
        r.render_frame(f, out.data() + (f - from) * kFrameValues);
    return out;
}

const char* kSquare = R"(
song volume=1
instrument sq wave=square filter=off attack=0 decay=0 sustain=1 release=0 volume=1
pattern long sq step=64
  a4
section a
  long
)";

} // namespace

TEST_CASE("song: lanes loop through their span, notes cut at its end") {
    const Score s = score_of(R"(
instrument i
pattern p i step=2
  c4 . e4 -
pattern q i step=8
  g4
section a
  p
section default
  q
)");
    const Song song = compile_song(s, {{"a", 0, 99}, {"b", 100, 199}});
    // Span a: 96000 samples; p is 8 rows = 23040 samples and starts 5 times.
    std::vector<std::int64_t> starts_a, gates_a;
    for (const NoteEvent& e : song.events)
        if (e.start < 96000) {
            starts_a.push_back(e.start);
            gates_a.push_back(e.gate);
        }
    CHECK(starts_a ==
          std::vector<std::int64_t>{0, 11520, 23040, 34560, 46080, 57600, 69120, 80640, 92160});
    // c4 2 rows (5760), e4 held 4 rows (11520) but the last c4 ... the span ends at 96000.
    CHECK(gates_a ==
          std::vector<std::int64_t>{5760, 11520, 5760, 11520, 5760, 11520, 5760, 11520, 3840});
    // Span b has no section of its own: "default", from its own first frame.
    std::vector<std::int64_t> starts_b;
    for (const NoteEvent& e : song.events)
        if (e.start >= 96000) starts_b.push_back(e.start);
    CHECK(starts_b == std::vector<std::int64_t>{96000, 119040, 142080, 165120, 188160});
    CHECK(song.frames == 200);
    CHECK(song.events[0].end == 5760 + 50 * 48); // release 50 ms by default
}

TEST_CASE("renderer: a square voice's first sample and its pitch") {
    const Song song = compile_song(score_of(kSquare), {{"a", 0, 99}});
    Renderer r(song, nullptr, knot::EvalMode::spline, "t.score");
    const std::vector<std::int16_t> pcm = render(r, 0, 49); // one second
    // +32767 through volume 1 and the centre pan 23170/32768: 32767 * 23170 >> 15.
    CHECK(pcm[0] == 23169);
    CHECK(pcm[1] == 23169);
    int crossings = 0;
    for (std::size_t i = 2; i < pcm.size(); i += 2)
        crossings += (pcm[i] >= 0) != (pcm[i - 2] >= 0);
    // 440 Hz: 880 sign changes a second.
    CHECK(crossings >= 879);
    CHECK(crossings <= 881);
}

TEST_CASE("renderer: the echo repeats at its delay, gain and side") {
    const Song song = compile_song(score_of(R"(
song volume=1
echo rows=1 feedback=0.5 taps=2
instrument blip wave=sine filter=off attack=0 decay=40 sustain=0 release=0 volume=1 pan=-1 echo=1 oneshot
pattern p blip step=64
  a5
section a
  p
)"),
                                   {{"a", 0, 99}});
    Renderer r(song, nullptr, knot::EvalMode::spline, "t.score");
    const std::vector<std::int16_t> pcm = render(r, 0, 9);
    // The blip (40 ms = 1920 samples) is hard left. The first repeat comes one
    // row (2880 samples) later at half the level, three quarters of it left and
    // a quarter right; the second at a quarter of the level, leaning right.
    double dry = 0, tap1_right = 0, tap2_right = 0, tap1_left = 0;
    for (int i = 0; i < 2880; ++i) {
        dry += std::abs(pcm[static_cast<std::size_t>(2 * i)]);
        CHECK(pcm[static_cast<std::size_t>(2 * i + 1)] == 0);
        tap1_left += std::abs(pcm[static_cast<std::size_t>(2 * (2880 + i))]);
        tap1_right += std::abs(pcm[static_cast<std::size_t>(2 * (2880 + i) + 1)]);
        tap2_right += std::abs(pcm[static_cast<std::size_t>(2 * (5760 + i) + 1)]);
    }
    // The dry left is the send times 32767/32768 (hard-left pan).
    CHECK(tap1_left / dry == doctest::Approx(0.5 * 0.75).epsilon(0.01));
    CHECK(tap1_right / dry == doctest::Approx(0.5 * 0.25).epsilon(0.01));
    CHECK(tap2_right / dry == doctest::Approx(0.25 * 0.75).epsilon(0.01));
}

TEST_CASE("renderer: a track drives the volume, sampled per frame and ramped inside it") {
    const knot::TrackSet tracks =
        tracks_of("track vol dims=1 q=14 interp=linear\n  0 0\n  100 1\n");
    const Song song = compile_song(score_of(R"(
song volume=1
instrument sq wave=square filter=off attack=0 decay=0 sustain=1 release=0 volume=vol
pattern long sq step=64
  a4
section a
  long
)"),
                                   {{"a", 0, 199}});
    Renderer r(song, &tracks, knot::EvalMode::spline, "t.score");
    const std::vector<std::int16_t> pcm = render(r, 0, 149);
    const auto peak = [&](knot::Frame f) {
        int p = 0;
        for (int i = 0; i < kFrameValues; ++i)
            p = std::max(p, std::abs(int{pcm[static_cast<std::size_t>(f * kFrameValues + i)]}));
        return p;
    };
    // The square's level after the voice's DC blocker overshoots a little at
    // each edge, so levels are compared with frame 120's (volume 1 held).
    const double full = peak(120);
    CHECK(full == doctest::Approx(23169).epsilon(0.04));
    CHECK(peak(0) / full < 0.011);                                 // volume 0 .. 0.01 in frame 0
    CHECK(peak(50) / full == doctest::Approx(0.51).epsilon(0.01)); // 0.5 .. 0.51 in frame 50
    CHECK(peak(99) / full == doctest::Approx(1.0).epsilon(0.01));
}

TEST_CASE("renderer: linear and spline tracks sound different between keys") {
    const knot::TrackSet tracks = tracks_of(
        "track cut dims=1 interp=catmull-rom\n  0 200\n  50 3000\n  100 400\n  150 5000\n");
    const Song song = compile_song(score_of(R"(
instrument bass wave=saw cutoff=cut resonance=0.5
pattern long bass step=64
  a2
section a
  long
)"),
                                   {{"a", 0, 199}});
    Renderer spline(song, &tracks, knot::EvalMode::spline, "t.score");
    Renderer linear(song, &tracks, knot::EvalMode::linear, "t.score");
    const std::vector<std::int16_t> a = render(spline, 0, 30), b = render(linear, 0, 30);
    CHECK_FALSE(a == b);
}

TEST_CASE("renderer: a missing or unfit track is an error at its score position") {
    const Song song = compile_song(score_of("instrument i cutoff=nope\n"), {{"a", 0, 9}});
    const knot::TrackSet tracks = tracks_of("track pos dims=2\n  0 1 2\n");
    CHECK_THROWS_WITH(
        Renderer(song, &tracks, knot::EvalMode::spline, "t.score"),
        "t.score:1:21: error: unknown track 'nope' (expected a track of the track file)");
    const Song two = compile_song(score_of("instrument i cutoff=pos\n"), {{"a", 0, 9}});
    CHECK_THROWS_WITH(Renderer(two, &tracks, knot::EvalMode::spline, "t.score"),
                      "t.score:1:21: error: track 'pos' is not a plain 1-dimensional track "
                      "(expected dims=1, no angle)");
}

TEST_CASE("renderer: any frame after any seek is the frame played in order") {
    const knot::TrackSet tracks =
        tracks_of("track cut dims=1 interp=catmull-rom\n  0 300\n  100 4000\n  300 500\n");
    const Song song = compile_song(score_of(R"(
echo rows=4 feedback=0.6 taps=4
instrument pad wave=saw detune=0.01 cutoff=cut resonance=0.7 attack=300 release=900 echo=0.5
instrument hat wave=noise filter=high cutoff=7000 decay=30 sustain=0 oneshot echo=0.3
pattern chords pad step=16
  a3+c4+e4 f3+a3+c4
pattern hats hat step=2
  c5 c5@3 . c5
section a
  chords
  hats
)"),
                                   {{"a", 0, 299}});
    Renderer ordered(song, &tracks, knot::EvalMode::spline, "t.score");
    const std::vector<std::int16_t> all = render(ordered, 0, 320);
    const auto frame = [&](knot::Frame f) {
        return std::vector<std::int16_t>(all.begin() + f * kFrameValues,
                                         all.begin() + (f + 1) * kFrameValues);
    };
    Renderer jumping(song, &tracks, knot::EvalMode::spline, "t.score");
    std::vector<std::int16_t> one(kFrameValues);
    for (knot::Frame f : {250, 40, 41, 0, 299, 300, 7, 180, 181, 320}) {
        CAPTURE(f);
        jumping.render_frame(f, one.data());
        CHECK(one == frame(f));
    }
    long long energy = 0;
    for (std::int16_t v : frame(250))
        energy += std::abs(v);
    CHECK(energy > 100000); // not silence: the check above compares music
}
