// A track file's q is free: the same motion written with two q values renders
// the same frames, for every plain track the demo reads.
#include "demo_fixture.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace knot;
using test::differing_pixels;
using test::distinct_colors;

namespace {

// A linear two-key track through real values a (at frame f1) and b (at f2),
// written in Q format q. Values that are multiples of 1/8 make the midpoint a
// multiple of 1/16, exact at q=4 and at q=8.
Track linear_track(const Track& like, int q, Frame f1, const std::vector<double>& a, Frame f2,
                   const std::vector<double>& b) {
    Track t;
    t.name = like.name;
    t.dims = like.dims;
    t.q = q;
    Key k1, k2;
    k1.frame = f1;
    k2.frame = f2;
    for (int d = 0; d < like.dims; ++d) {
        const auto i = static_cast<std::size_t>(d);
        k1.value[i] = static_cast<std::int32_t>(std::lround(a[i] * (1 << q)));
        k2.value[i] = static_cast<std::int32_t>(std::lround(b[i] * (1 << q)));
    }
    k1.interp = Interp::linear;
    t.keys = {k1, k2};
    build_track(t);
    return t;
}

// The original track's real value at a frame, on the 1/8 grid, in -100..100
// (so that it fits int16 at q=8).
std::vector<double> eighths_at(const Track& t, Frame f) {
    const TrackValue v = sample(t, f, EvalMode::spline);
    std::vector<double> out;
    for (int d = 0; d < t.dims; ++d) {
        const double real = to_real(t, v[static_cast<std::size_t>(d)]);
        out.push_back(std::clamp(std::round(real * 8) / 8, -100.0, 100.0));
    }
    return out;
}

std::unique_ptr<Framebuffer> render_with(const TrackSet& set, Frame frame) {
    const DemoPtr demo = make_demo(set);
    auto fb = std::make_unique<Framebuffer>();
    render_frame(*demo, frame, RenderOptions{}, *fb);
    return fb;
}

} // namespace

TEST_CASE("the same motion at q=4 and at q=8 renders the same frame, for every plain track") {
    // Motion blur mixes in the frames just before, where a linear track's
    // values are off the 1/16 grid and round differently at q=4 and q=8:
    // with the blur off, a frame depends on its own samples alone.
    TrackSet base = test::default_tracks();
    for (const TrackRequirement& r : demo_requirements()) {
        if (!r.name.ends_with(".blur")) continue;
        const Track& blur = base.tracks[static_cast<std::size_t>(base.find(r.name))];
        base.tracks[static_cast<std::size_t>(base.find(r.name))] =
            linear_track(blur, blur.q, 0, {0.0}, demo_frame_count(), {0.0});
    }
    for (const TrackRequirement& r : demo_requirements()) {
        if (r.angle || r.orientation) continue; // angle and orientation tracks have no free q
        CAPTURE(r.name);
        // The scene that reads the track (the demo-wide ones: the first scene).
        const auto scene = std::find_if(demo_scenes().begin(), demo_scenes().end(),
                                        [&](const SceneInfo& s) { return s.name == r.scene; });
        const Frame first =
            scene == demo_scenes().end() ? demo_scenes().front().first : scene->first;
        const Frame f1 = first + 100, f2 = first + 300, mid = first + 200;
        const Track& original = base.tracks[static_cast<std::size_t>(base.find(r.name))];
        const std::vector<double> a = eighths_at(original, f1), b = eighths_at(original, f2);
        std::unique_ptr<Framebuffer> frames[2];
        for (int i = 0; i < 2; ++i) {
            TrackSet set = base;
            set.tracks[static_cast<std::size_t>(set.find(r.name))] =
                linear_track(original, i == 0 ? 4 : 8, f1, a, f2, b);
            frames[i] = render_with(set, mid);
        }
        CHECK(distinct_colors(*frames[0]) > 20); // a picture, not a fade
        CHECK(differing_pixels(*frames[0], *frames[1]) == 0);
    }
}

TEST_CASE("title.camera.pos written at q=4 instead of q=8 gives the same frame 300") {
    // The case a user hit: a dumped file with the camera's header changed to
    // q=4 put the camera 16 times too close. Keys on the 1/16 grid, so both
    // formats hold them exactly; frame 300 is midway between keys 200 and 400.
    const TrackSet& base = test::default_tracks();
    const Track& cam = base.tracks[static_cast<std::size_t>(base.find("title.camera.pos"))];
    std::unique_ptr<Framebuffer> frames[2];
    for (int i = 0; i < 2; ++i) {
        TrackSet set = base;
        set.tracks[static_cast<std::size_t>(set.find(cam.name))] =
            linear_track(cam, i == 0 ? 8 : 4, 200, {1.5, 1, -11}, 400, {-1, 0.25, -10});
        frames[i] = render_with(set, 300);
    }
    CHECK(distinct_colors(*frames[0]) > 100);
    CHECK(differing_pixels(*frames[0], *frames[1]) == 0);
    // And not the same as a camera 16 times closer (what the bug drew).
    TrackSet closer = base;
    closer.tracks[static_cast<std::size_t>(closer.find(cam.name))] = linear_track(
        cam, 8, 200, {1.5 / 16, 1.0 / 16, -11.0 / 16}, 400, {-1.0 / 16, 0.25 / 16, -10.0 / 16});
    CHECK(differing_pixels(*frames[0], *render_with(closer, 300)) > 1000);
}
