// make_demo refuses track sets the demo cannot run on, naming the track.
#include "demo_fixture.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace knot;

namespace {

std::string error_of(const TrackSet& set) {
    try {
        make_demo(set);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TrackSet without(const std::string& name) {
    TrackSet set = test::default_tracks();
    set.tracks.erase(set.tracks.begin() + set.find(name));
    return set;
}

} // namespace

TEST_CASE("make_demo accepts the default tracks and keeps them") {
    const DemoPtr demo = make_demo(test::default_tracks());
    REQUIRE(demo != nullptr);
    CHECK(demo_tracks(*demo).tracks.size() == test::default_tracks().tracks.size());
    CHECK(same_definition(demo_tracks(*demo).tracks[0], test::default_tracks().tracks[0]));
}

TEST_CASE("a missing track is named") {
    CHECK(error_of(without("morph.weight")) ==
          "the demo needs track 'morph.weight' (dims=1), which is missing");
    CHECK(error_of(without("torus.rot")) ==
          "the demo needs track 'torus.rot' (dims=3 angle), which is missing");
    CHECK(error_of(TrackSet{}) == "the demo needs track 'fade' (dims=1), which is missing");
}

TEST_CASE("a track with the wrong dimensions or unit is named") {
    TrackSet set = test::default_tracks();
    Track& zoom = set.tracks[static_cast<std::size_t>(set.find("torus.camera.zoom"))];
    zoom.dims = 2;
    CHECK(error_of(set) == "track 'torus.camera.zoom' has dims=2, the demo needs dims=1");

    TrackSet angle = test::default_tracks();
    angle.tracks[static_cast<std::size_t>(angle.find("flight.rings.rot"))].angle = false;
    CHECK(error_of(angle) == "track 'flight.rings.rot' has dims=1, the demo needs dims=1 angle");
}

TEST_CASE("an unbuilt track is built, and a broken one is refused by name") {
    TrackSet set = test::default_tracks();
    Track& fade = set.tracks[static_cast<std::size_t>(set.find("fade"))];
    fade.built = false;
    fade.segments.clear();
    CHECK(error_of(set).empty());

    fade.keys[1].frame = fade.keys[0].frame; // not after the previous key
    const std::string e = error_of(set);
    CHECK(e.find("track 'fade' key 1") == 0);
}

TEST_CASE("extra tracks are ignored") {
    TrackSet set = test::default_tracks();
    Track extra;
    extra.name = "not.used";
    extra.keys.push_back(Key{});
    build_track(extra);
    set.tracks.push_back(extra);
    CHECK(error_of(set).empty());
}
