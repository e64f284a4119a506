// The default tracks: they parse cleanly, match the demo's requirements, are
// the text of effects/demo.tracks, and put a key on every scene's first frame.
#include "demo_fixture.hpp"
#include "effects/scene.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

using namespace knot;
using knot::test::default_tracks;

TEST_CASE("the default tracks parse with no diagnostics against the demo's requirements") {
    const std::vector<TrackSpec> schema = demo_schema();
    const ParsedTracks parsed =
        parse_track_file(default_tracks_text(), kDefaultTracksName, &schema);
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
    const std::string file =
        test::read_file(std::string(KNOT_TEST_DATA_DIR) + "/../effects/demo.tracks");
    CHECK(default_tracks_text() == file);
}

TEST_CASE("the scenes tile the timeline in the order and lengths of the scene table") {
    const std::vector<fx::SceneEntry>& table = fx::scene_table();
    const std::vector<SceneInfo>& scenes = demo_scenes();
    REQUIRE(scenes.size() == table.size());
    REQUIRE(scenes.size() >= 4);
    Frame first = 0;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        CAPTURE(scenes[i].name);
        CHECK(scenes[i].name == table[i].name);
        CHECK(scenes[i].first == first);
        CHECK(scenes[i].last == first + table[i].length - 1);
        CHECK(scene_at(scenes[i].first) == static_cast<int>(i));
        CHECK(scene_at(scenes[i].last) == static_cast<int>(i));
        first += table[i].length;
    }
    CHECK(demo_frame_count() == first);
    CHECK(demo_frame_count() >= 60 * kFramesPerSecond); // over a minute
    CHECK(scene_at(-5) == 0);
    CHECK(scene_at(demo_frame_count() + 100) == static_cast<int>(scenes.size()) - 1);
}

TEST_CASE("the requirements are the demo-wide tracks, then every scene's tracks named after it") {
    const std::vector<TrackRequirement>& req = demo_requirements();
    std::size_t i = 0;
    for (const char* name : {"fade", "light.dir", "music.volume", "music.bass.cutoff",
                             "music.pad.cutoff", "music.lead.cutoff", "music.arp.pw"}) {
        REQUIRE(i < req.size());
        CHECK(req[i].name == name);
        CHECK(req[i].scene.empty());
        ++i;
    }
    for (const fx::SceneEntry& e : fx::scene_table())
        for (const fx::TrackNeed& t : e.tracks) {
            REQUIRE(i < req.size());
            CHECK(req[i].name == std::string(e.name) + "." + std::string(t.name));
            CHECK(req[i].scene == e.name);
            CHECK(req[i].dims == t.dims);
            CHECK(req[i].unit == t.unit);
            CHECK(req[i].angle == (t.unit == Unit::angle));
            ++i;
        }
    CHECK(i == req.size());
    // The schema says the same, names, dims and angle flags.
    const std::vector<TrackSpec> schema = demo_schema();
    REQUIRE(schema.size() == req.size());
    for (std::size_t k = 0; k < req.size(); ++k) {
        CAPTURE(req[k].name);
        CHECK(schema[k].name == req[k].name);
        CHECK(schema[k].dims == req[k].dims);
        CHECK(schema[k].angle == req[k].angle);
    }
}

TEST_CASE("a scene binds only the tracks its table entry lists") {
    const fx::SceneEntry entry{"title", 10, nullptr, {{"camera.pos", 3, Unit::world}}};
    const UserTextures none;
    const fx::Binder bind(default_tracks(), entry, none);
    CHECK(bind("camera.pos").index == default_tracks().find("title.camera.pos"));
    CHECK_THROWS_AS(bind("camera.zoom"), std::logic_error); // in the file, not in the entry
    const fx::SceneEntry ghost{"ghost", 10, nullptr, {{"camera.pos", 3, Unit::world}}};
    CHECK_THROWS_AS(fx::Binder(default_tracks(), ghost, none)("camera.pos"), std::logic_error);
}

TEST_CASE("at frame 0 and every scene's first frame each track is on a key or held") {
    const TrackSet& set = default_tracks();
    std::vector<Frame> frames;
    for (const SceneInfo& s : demo_scenes())
        frames.push_back(s.first);
    for (const Track& t : set.tracks) {
        CAPTURE(t.name);
        for (Frame f : frames) {
            CAPTURE(f);
            const bool on_key = std::any_of(t.keys.begin(), t.keys.end(),
                                            [&](const Key& k) { return k.frame == f; });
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
    for (const char* name : {"fade", "light.dir", "music.volume", "music.bass.cutoff",
                             "music.pad.cutoff", "music.lead.cutoff", "music.arp.pw"}) {
        const Track& t = set.tracks[static_cast<std::size_t>(set.find(name))];
        for (const SceneInfo& s : demo_scenes())
            CHECK(std::any_of(t.keys.begin(), t.keys.end(),
                              [&](const Key& k) { return k.frame == s.first; }));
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

TEST_CASE("a scene's texture is the user's when its slot is given, its own otherwise") {
    const fx::SceneEntry entry{"tunnel", 10, nullptr, {}, {{"wall", "a wall"}}};
    const Texture own = make_texture(1),
                  user = make_checker_texture(2, 0, rgb(1, 2, 3), rgb(4, 5, 6));
    const UserTextures none, given = {{"tunnel.wall", user}};
    CHECK(fx::Binder(default_tracks(), entry, none).texture("wall", own).texels == own.texels);
    CHECK(fx::Binder(default_tracks(), entry, given).texture("wall", own).texels == user.texels);
    CHECK(fx::Binder(default_tracks(), entry, given).texture("wall", own).log2_size == 2);
    // Not in the entry: a programming error, as for tracks.
    CHECK_THROWS_AS(fx::Binder(default_tracks(), entry, given).texture("floor", own),
                    std::logic_error);
}

TEST_CASE(
    "the texture slots are the scene table's, named SCENE.NAME, and make_demo refuses others") {
    std::vector<std::string> expected;
    for (const fx::SceneEntry& e : fx::scene_table())
        for (const fx::TextureNeed& t : e.textures)
            expected.push_back(std::string(e.name) + "." + std::string(t.name));
    std::vector<std::string> names;
    for (const TextureSlot& s : demo_texture_slots())
        names.push_back(s.name);
    CHECK(names == expected);
    CHECK(names == std::vector<std::string>{"morph.checks", "tunnel.wall", "chrome.map"});
    const UserTextures bogus = {{"tunnel.floor", make_texture(1)}};
    CHECK_THROWS_AS(make_demo(default_tracks(), bogus), std::invalid_argument);
    const UserTextures fine = {{"chrome.map", make_texture(1)}};
    CHECK(make_demo(default_tracks(), fine) != nullptr);
}
