// render_frame: identical linear and spline frames on key frames, visibly
// different ones between keys, deterministic in any order and on any thread,
// and never blank.
#include "demo_fixture.hpp"
#include "engine/falcon.hpp"

#include <doctest/doctest.h>

#include <thread>

using namespace knot;
using test::differing_pixels;
using test::distinct_colors;
using test::render;

TEST_CASE("at every scene's first frame linear and spline give the same picture") {
    // Every track has a key there (or holds), so the two paths agree. The
    // fade is black or white on those frames, which would make the check
    // empty: it is held at 1.0 here so that the scene itself is compared.
    TrackSet set = test::default_tracks();
    Track& fade = set.tracks[static_cast<std::size_t>(set.find("fade"))];
    Key one;
    one.value[0] = 1 << fade.q;
    fade.keys = {one};
    build_track(fade);
    const DemoPtr demo = make_demo(set);
    for (const SceneInfo& s : demo_scenes()) {
        CAPTURE(s.name);
        for (bool falcon : {false, true}) {
            CAPTURE(falcon);
            auto lin = std::make_unique<Framebuffer>(), spl = std::make_unique<Framebuffer>();
            render_frame(*demo, s.first, RenderOptions{EvalMode::linear, falcon}, *lin);
            render_frame(*demo, s.first, RenderOptions{EvalMode::spline, falcon}, *spl);
            CHECK(distinct_colors(*spl) > 20); // the scene, not a fade
            CHECK(differing_pixels(*lin, *spl) == 0);
        }
    }
}

TEST_CASE("a frame in the middle of every scene differs visibly between linear and spline") {
    for (const SceneInfo& s : demo_scenes()) {
        CAPTURE(s.name);
        // 75 frames in: inside the first segment of every track of the scene.
        const Frame f = s.first + 75;
        const auto lin = render(f, EvalMode::linear);
        const auto spl = render(f, EvalMode::spline);
        CHECK(differing_pixels(*lin, *spl) > 400);
    }
}

TEST_CASE("render_frame is deterministic, in any order") {
    const std::vector<Frame> frames = {2510, 120, 3400, 775, 1600, 2510, 0};
    std::vector<std::unique_ptr<Framebuffer>> first;
    for (Frame f : frames)
        first.push_back(render(f, EvalMode::spline));
    // Again in reverse order, and the same frame twice in a row.
    for (std::size_t i = frames.size(); i-- > 0;) {
        CAPTURE(frames[i]);
        const auto again = render(frames[i], EvalMode::spline);
        CHECK(differing_pixels(*again, *first[i]) == 0);
        CHECK(differing_pixels(*render(frames[i], EvalMode::spline), *again) == 0);
    }
    CHECK(differing_pixels(*first[0], *first[5]) == 0);
}

TEST_CASE("render_frame gives the same bits on two threads at once") {
    const std::vector<Frame> frames = {300, 1000, 1800, 2600, 3100};
    std::vector<std::unique_ptr<Framebuffer>> serial;
    for (Frame f : frames)
        serial.push_back(render(f, EvalMode::spline));
    std::vector<std::unique_ptr<Framebuffer>> a(frames.size()), b(frames.size());
    std::thread ta([&] {
        for (std::size_t i = 0; i < frames.size(); ++i)
            a[i] = render(frames[i], EvalMode::spline);
    });
    std::thread tb([&] {
        for (std::size_t i = frames.size(); i-- > 0;)
            b[i] = render(frames[i], EvalMode::spline);
    });
    ta.join();
    tb.join();
    for (std::size_t i = 0; i < frames.size(); ++i) {
        CAPTURE(frames[i]);
        CHECK(differing_pixels(*a[i], *serial[i]) == 0);
        CHECK(differing_pixels(*b[i], *serial[i]) == 0);
    }
}

TEST_CASE("frames are not blank") {
    for (const SceneInfo& s : demo_scenes()) {
        CAPTURE(s.name);
        const Frame f = (s.first + s.last) / 2;
        CHECK(distinct_colors(*render(f, EvalMode::spline)) > 100);
        CHECK(distinct_colors(*render(f, EvalMode::linear)) > 100);
    }
}

TEST_CASE("the fades: every scene starts and ends flat black or white, the demo black") {
    // The fade track sits on 0 (black) or 2 (white) at every scene's first
    // and last frame, whatever the scene table's lengths are.
    for (const SceneInfo& s : demo_scenes())
        for (Frame f : {s.first, s.last})
            for (EvalMode mode : {EvalMode::spline, EvalMode::linear}) {
                CAPTURE(f);
                const auto fb = render(f, mode);
                CHECK(distinct_colors(*fb) == 1);
                CHECK((fb->color[12345] == rgb(0, 0, 0) || fb->color[12345] == rgb(255, 255, 255)));
            }
    CHECK(render(0, EvalMode::spline)->color[0] == rgb(0, 0, 0));
    CHECK(render(demo_frame_count() - 1, EvalMode::spline)->color[0] == rgb(0, 0, 0));
}

TEST_CASE("the Falcon look: RGB565 colours, every line doubled") {
    const auto fb = render(1000, EvalMode::spline, true);
    bool quantized = true, doubled = true;
    for (int y = 0; y < kScreenH; ++y)
        for (int x = 0; x < kScreenW; ++x) {
            const Pixel p = fb->color[static_cast<std::size_t>(y * kScreenW + x)];
            quantized = quantized && falcon_quantize(p) == p;
            if (y % 2 == 1)
                doubled =
                    doubled && p == fb->color[static_cast<std::size_t>((y - 1) * kScreenW + x)];
        }
    CHECK(quantized);
    CHECK(doubled);
    CHECK(distinct_colors(*fb) > 50);
    CHECK(differing_pixels(*fb, *render(1000, EvalMode::spline)) > 10000);
}
