// Every track the demo reads, at the ends of its documented range: plain
// tracks at raw -32768 and 32767 with q=0 (the largest real values any q
// allows), angle tracks at -+16384 turns (kAngleLimit). The scenes' arithmetic
// must stay defined there: under `scripts/test --sanitize` any signed
// overflow or bad shift halts this test. Outside the sanitizer it checks what
// can be said exactly about such frames.
#include "demo_fixture.hpp"
#include "splines/orientation.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>

using namespace knot;
using test::differing_pixels;
using test::distinct_colors;

namespace {

enum class Pattern { min, max, alternate }; // alternate: min, max, min... by dimension

std::int32_t extreme(bool angle, bool high) {
    if (angle) return high ? kAngleLimit : -kAngleLimit;
    return high ? kValueMax : kValueMin;
}

// A track holding one value: every dimension at an end of its range.
Track held(const TrackRequirement& r, Pattern p) {
    if (r.orientation) { // Euler keys at the ends of their range, +-360 degrees
        Track t = make_orientation_track(r.name);
        const auto at = [p](int d) {
            const bool high = p == Pattern::max || (p == Pattern::alternate && d % 2 == 1);
            return static_cast<std::int32_t>(high ? kOrientationAngleLimit
                                                  : -kOrientationAngleLimit);
        };
        t.keys = {make_euler_key(0, at(0), at(1), at(2))};
        build_track(t);
        return t;
    }
    Track t;
    t.name = r.name;
    t.dims = r.dims;
    t.angle = r.angle;
    t.q = 0;
    Key k;
    for (int d = 0; d < r.dims; ++d) {
        const bool high = p == Pattern::max || (p == Pattern::alternate && d % 2 == 1);
        k.value[static_cast<std::size_t>(d)] = extreme(r.angle, high);
    }
    t.keys = {k};
    build_track(t);
    return t;
}

void replace(TrackSet& set, const Track& t) {
    set.tracks[static_cast<std::size_t>(set.find(t.name))] = t;
}

// The frames a track is seen in: the middle of its scene, or of every scene
// for the demo-wide tracks.
std::vector<Frame> frames_of(const TrackRequirement& r) {
    std::vector<Frame> out;
    for (const SceneInfo& s : demo_scenes())
        if (r.scene.empty() || r.scene == s.name) out.push_back((s.first + s.last) / 2);
    return out;
}

std::unique_ptr<Framebuffer> render_with(const TrackSet& set, Frame f, bool falcon = false) {
    const DemoPtr demo = make_demo(set);
    auto fb = std::make_unique<Framebuffer>();
    render_frame(*demo, f, RenderOptions{EvalMode::spline, falcon}, *fb);
    return fb;
}

} // namespace

TEST_CASE("each track at its minimum, its maximum and alternating renders without overflow") {
    for (const TrackRequirement& r : demo_requirements())
        for (Pattern p : {Pattern::min, Pattern::max, Pattern::alternate}) {
            CAPTURE(r.name);
            CAPTURE(static_cast<int>(p));
            TrackSet set = test::default_tracks();
            replace(set, held(r, p));
            for (Frame f : frames_of(r)) {
                CAPTURE(f);
                const auto a = render_with(set, f);
                const auto b = render_with(set, f, true);
                CHECK(differing_pixels(*a, *render_with(set, f)) == 0); // still a pure function
                CHECK(distinct_colors(*b) >= 1);
            }
        }
}

TEST_CASE("every track of a scene at its extremes at once renders without overflow") {
    for (const SceneInfo& s : demo_scenes())
        for (Pattern p : {Pattern::min, Pattern::max, Pattern::alternate}) {
            CAPTURE(s.name);
            CAPTURE(static_cast<int>(p));
            TrackSet set = test::default_tracks();
            for (const TrackRequirement& r : demo_requirements())
                if (r.scene == s.name || (r.scene.empty() && r.name != "fade"))
                    replace(set, held(r, p));
            const auto fb = render_with(set, (s.first + s.last) / 2);
            CHECK(differing_pixels(*fb, *render_with(set, (s.first + s.last) / 2)) == 0);
        }
}

TEST_CASE("the fade at its extremes is clamped to black and white") {
    const TrackRequirement* fade = nullptr;
    for (const TrackRequirement& r : demo_requirements())
        if (r.name == "fade") fade = &r;
    REQUIRE(fade != nullptr);
    for (Pattern p : {Pattern::min, Pattern::max}) {
        TrackSet set = test::default_tracks();
        replace(set, held(*fade, p));
        for (Frame f : frames_of(*fade)) {
            CAPTURE(f);
            const auto fb = render_with(set, f);
            CHECK(distinct_colors(*fb) == 1);
            CHECK(fb->color[777] == (p == Pattern::min ? rgb(0, 0, 0) : rgb(255, 255, 255)));
        }
    }
}

TEST_CASE("a twist of 16384 turns is no twist: each letter turns whole turns") {
    // twist * slot / 2 with slot -3, -1, 1, 3 and twist = 2^30 binary units is
    // a whole number of turns for every letter, so the frame is that of twist 0.
    const Frame f = (demo_scenes().front().first + demo_scenes().front().last) / 2;
    TrackRequirement twist;
    for (const TrackRequirement& r : demo_requirements())
        if (r.name == "title.letters.twist") twist = r;
    REQUIRE(twist.angle);
    TrackSet zero = test::default_tracks();
    Track none = held(twist, Pattern::max);
    none.keys[0].value[0] = 0;
    build_track(none);
    replace(zero, none);
    const auto reference = render_with(zero, f);
    for (Pattern p : {Pattern::min, Pattern::max}) {
        TrackSet set = test::default_tracks();
        replace(set, held(twist, p));
        CHECK(differing_pixels(*render_with(set, f), *reference) == 0);
    }
}
