// The default tracks: they parse cleanly, match the demo's requirements, are
// the text of effects/demo.tracks, and put a key on every scene's first frame.
#include "demo_fixture.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>

using namespace knot;
using knot::test::default_tracks;

TEST_CASE("the default tracks parse with no diagnostics against the demo's requirements") {
    const std::vector<TrackSpec> schema = test::demo_schema();
    const ParsedTracks parsed = parse_track_file(default_tracks_text(), kDefaultTracksName, &schema);
    CHECK(parsed.diagnostics.empty());
    CHECK(parsed.set.tracks.size() == demo_requirements().size());
    for (const TrackRequirement& r : demo_requirements()) {
        CAPTURE(r.name);
        const int i = parsed.set.find(r.name);
        REQUIRE(i >= 0);
        const Track& t = parsed.set.tracks[static_cast<std::size_t>(i)];
        CHECK(t.dims == r.dims);
        CHECK(t.angle == r.angle);
        CHECK(t.built);
    }
}

TEST_CASE("the compiled-in tracks are exactly effects/demo.tracks") {
    const std::string file = test::read_file(std::string(KNOT_TEST_DATA_DIR) + "/../effects/demo.tracks");
    CHECK(default_tracks_text() == file);
}

TEST_CASE("the demo lasts over a minute in at least four scenes that tile the timeline") {
    CHECK(demo_frame_count() >= 3000);
    CHECK(demo_frame_count() == 3450);
    const std::vector<SceneInfo>& scenes = demo_scenes();
    REQUIRE(scenes.size() >= 4);
    CHECK(scenes.size() == 5);
    CHECK(scenes.front().first == 0);
    CHECK(scenes.back().last == demo_frame_count() - 1);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        CAPTURE(scenes[i].name);
        CHECK(scenes[i].last >= scenes[i].first);
        if (i > 0) CHECK(scenes[i].first == scenes[i - 1].last + 1);
        CHECK(scene_at(scenes[i].first) == static_cast<int>(i));
        CHECK(scene_at(scenes[i].last) == static_cast<int>(i));
    }
    CHECK(scene_at(-5) == 0);
    CHECK(scene_at(demo_frame_count() + 100) == static_cast<int>(scenes.size()) - 1);
    CHECK(scenes[1].name == "torus");
}

TEST_CASE("at frame 0 and every scene's first frame each track is on a key or held") {
    const TrackSet& set = default_tracks();
    std::vector<Frame> frames;
    for (const SceneInfo& s : demo_scenes()) frames.push_back(s.first);
    for (const Track& t : set.tracks) {
        CAPTURE(t.name);
        for (Frame f : frames) {
            CAPTURE(f);
            const bool on_key = std::any_of(t.keys.begin(), t.keys.end(), [&](const Key& k) { return k.frame == f; });
            const bool held = f <= t.keys.front().frame || f >= t.keys.back().frame;
            CHECK((on_key || held));
            CHECK(sample(t, f, EvalMode::linear) == sample(t, f, EvalMode::spline));
        }
    }
}

TEST_CASE("each scene's own tracks start on its first frame and end on its last") {
    const TrackSet& set = default_tracks();
    for (const SceneInfo& s : demo_scenes())
        for (const Track& t : set.tracks) {
            if (t.name.rfind(s.name + ".", 0) != 0) continue;
            CAPTURE(t.name);
            CHECK(t.keys.front().frame == s.first);
            CHECK(t.keys.back().frame == s.last);
        }
    // The demo-wide tracks have a key on every scene's first frame.
    for (const char* name : {"fade", "light.dir"}) {
        const Track& t = set.tracks[static_cast<std::size_t>(set.find(name))];
        for (const SceneInfo& s : demo_scenes())
            CHECK(std::any_of(t.keys.begin(), t.keys.end(), [&](const Key& k) { return k.frame == s.first; }));
    }
}

TEST_CASE("mid-segment the spline and linear values of the main tracks differ") {
    const TrackSet& set = default_tracks();
    // torus.camera.zoom: the article's example, keys 700 (2.0) and 850 (4.0).
    const Track& zoom = set.tracks[static_cast<std::size_t>(set.find("torus.camera.zoom"))];
    CHECK(sample(zoom, 700, EvalMode::spline)[0] == 512);
    CHECK(sample(zoom, 850, EvalMode::spline)[0] == 1024);
    CHECK(sample(zoom, 775, EvalMode::linear)[0] == 768);
    CHECK(sample(zoom, 775, EvalMode::spline)[0] != 768);
    for (const Track& t : set.tracks) {
        if (t.name == "fade") continue; // flat stretches between its fades
        CAPTURE(t.name);
        const Frame mid = (t.keys[0].frame + t.keys[1].frame) / 2;
        CHECK(sample(t, mid, EvalMode::linear) != sample(t, mid, EvalMode::spline));
    }
}

TEST_CASE("the HUD tracks exist") {
    CHECK(!demo_hud_tracks().empty());
    for (const std::string& name : demo_hud_tracks()) {
        CAPTURE(name);
        CHECK(default_tracks().find(name) >= 0);
    }
}
