// The demo's soundtrack: the built-in score parses, a section follows each
// scene of the running order, music plays to the demo's end, and the music.*
// tracks of the built-in track file drive it.
#include "effects/demo_music.hpp"
#include "splines/timeline.hpp"
#include "tests/effects/demo_fixture.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <vector>

TEST_CASE("demo music: the built-in score parses and names every scene of the demo") {
    const knot::synth::ParsedScore parsed =
        knot::synth::parse_score(knot::default_score_text(), knot::kDefaultScoreName);
    for (const auto& d : parsed.diagnostics)
        FAIL(d.text());
    for (const char* scene :
         {"title", "torus", "flight", "morph", "tunnel", "chrome", "finale", "default"}) {
        bool found = false;
        for (const auto& s : parsed.score.sections)
            found = found || s.scene == scene;
        CHECK_MESSAGE(found, scene);
    }
    CHECK(parsed.score.bpm_milli == 125000);
    CHECK(parsed.score.rows_per_beat_milli == 8000);
    // The track files' default timeline is the soundtrack's tempo.
    const knot::Timeline tl;
    CHECK(parsed.score.bpm_milli * tl.bpm.den == 1000 * tl.bpm.num);
    CHECK(parsed.score.rows_per_beat_milli * tl.rows_per_beat.den == 1000 * tl.rows_per_beat.num);
}

TEST_CASE("demo music: notes in every scene, to the end of the demo") {
    const knot::synth::Song& song = knot::demo_song();
    CHECK(song.frames == knot::demo_frame_count());
    for (const knot::SceneInfo& s : knot::demo_scenes()) {
        CAPTURE(s.name);
        int notes = 0;
        for (const auto& e : song.events)
            notes +=
                e.start >= std::int64_t{s.first} * 960 && e.start <= std::int64_t{s.last} * 960;
        CHECK(notes > 100);
    }
    CHECK(song.events.back().start > (std::int64_t{knot::demo_frame_count()} - 50) * 960);
}

TEST_CASE("demo music: bound to the demo's tracks, loud but never clipped hard") {
    const knot::DemoPtr demo = knot::make_demo(knot::test::default_tracks());
    knot::synth::Renderer music = knot::make_demo_music(*demo, knot::EvalMode::spline);
    std::vector<std::int16_t> pcm(knot::synth::kFrameValues);
    for (const knot::SceneInfo& s : knot::demo_scenes()) {
        CAPTURE(s.name);
        long long sum = 0;
        int peak = 0;
        for (knot::Frame f = s.first + 100; f < s.first + 150; ++f) {
            music.render_frame(f, pcm.data());
            for (std::int16_t v : pcm) {
                sum += std::abs(v);
                peak = std::max(peak, std::abs(int{v}));
            }
        }
        const double mean = static_cast<double>(sum) / (50.0 * knot::synth::kFrameValues);
        CHECK(mean > 1500);   // music, not silence
        CHECK(peak <= 32766); // the limiter's ceiling
    }
}
