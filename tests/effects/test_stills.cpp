// The side-by-side stills: --compare is the two frames exactly as rendered
// alone, under their labels; the trail is the phosphor-style maximum of the
// weighted frames, checked against a computation written here, and its blend
// and weights against values worked out by hand.
#include "demo_fixture.hpp"
#include "effects/stills.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace knot;
using test::render;

namespace {

// Pixels of side `side` (0 left, 1 right) under the label band that differ from fb.
int differing_from(const Still& s, int side, const Framebuffer& fb) {
    int n = 0;
    for (int y = 0; y < kScreenH; ++y)
        for (int x = 0; x < kScreenW; ++x)
            n += s.at(side * kScreenW + x, kStillLabelRows + y) !=
                 fb.color[static_cast<std::size_t>(y * kScreenW + x)];
    return n;
}

// Lit pixels of the band above side `side`.
int label_pixels(const Still& s, int side) {
    int n = 0;
    for (int y = 0; y < kStillLabelRows; ++y)
        for (int x = 0; x < kScreenW; ++x)
            n += s.at(side * kScreenW + x, y) != 0;
    return n;
}

} // namespace

TEST_CASE(
    "compare_still: the linear and the spline frame at full size, pixel for pixel, labelled") {
    const Frame f = 775; // between keys: the two differ
    const Still s = compare_still(test::default_demo(), f, false);
    REQUIRE(s.width == 640);
    REQUIRE(s.height == 212);
    REQUIRE(s.pixels.size() == 640u * 212u);
    const auto lin = render(f, EvalMode::linear), spl = render(f, EvalMode::spline);
    CHECK(differing_from(s, 0, *lin) == 0);
    CHECK(differing_from(s, 1, *spl) == 0);
    CHECK(differing_from(s, 1, *lin) > 500); // the right is not the linear frame
    // Each label is centred above its picture: "linear" and "spline" are 6
    // characters of 8 pixels, so x 136..183 of each side.
    CHECK(label_pixels(s, 0) > 40);
    CHECK(label_pixels(s, 1) > 40);
    for (int side = 0; side < 2; ++side)
        for (int y = 0; y < kStillLabelRows; ++y) {
            CHECK(s.at(side * kScreenW + 135, y) == 0);
            CHECK(s.at(side * kScreenW + 184, y) == 0);
        }
    // The Falcon look goes through to both sides.
    const Still falcon = compare_still(test::default_demo(), f, true);
    CHECK(differing_from(falcon, 0, *render(f, EvalMode::linear, true)) == 0);
    CHECK(differing_from(falcon, 1, *render(f, EvalMode::spline, true)) == 0);
}

TEST_CASE("trail_frames: the newest is --to, every N-th back to no earlier than --from") {
    CHECK(trail_frames(780, 920, 10) == std::vector<Frame>{780, 790, 800, 810, 820, 830, 840, 850,
                                                           860, 870, 880, 890, 900, 910, 920});
    CHECK(trail_frames(780, 920, 50) == std::vector<Frame>{820, 870, 920});
    CHECK(trail_frames(5, 5, 3) == std::vector<Frame>{5});
    CHECK(trail_frames(0, 2, 1) == std::vector<Frame>{0, 1, 2});
    CHECK(trail_frames(6, 5, 1).empty());
}

TEST_CASE("trail_weight_q8: 256 for the newest down to 64 for the oldest, in rounded equal steps") {
    CHECK(trail_weight_q8(0, 1) == 256);
    CHECK(trail_weight_q8(0, 2) == 256);
    CHECK(trail_weight_q8(1, 2) == 64);
    // n = 4: steps of 192 / 3 = 64.
    CHECK(trail_weight_q8(1, 4) == 192);
    CHECK(trail_weight_q8(2, 4) == 128);
    CHECK(trail_weight_q8(3, 4) == 64);
    // n = 15: 192 * 1 / 14 = 13.71 -> 14; 192 * 7 / 14 = 96; 192 * 13 / 14 = 178.29 -> 178.
    CHECK(trail_weight_q8(1, 15) == 242);
    CHECK(trail_weight_q8(7, 15) == 160);
    CHECK(trail_weight_q8(13, 15) == 78);
    CHECK(trail_weight_q8(14, 15) == 64);
}

TEST_CASE("trail_blend: per channel the larger of what is there and the weighted frame") {
    Pixel acc[3] = {rgb(10, 200, 30), rgb(0, 0, 0), rgb(255, 255, 255)};
    const Pixel frame[3] = {rgb(100, 100, 100), rgb(255, 1, 3), rgb(0, 0, 0)};
    trail_blend(acc, frame, 3, 128);
    // 100 * 128 / 256 = 50; 255 * 128 / 256 = 127.5 -> 128; 1 * 0.5 = 0.5 -> 1; 3 * 0.5 = 1.5 -> 2.
    CHECK(acc[0] == rgb(50, 200, 50));
    CHECK(acc[1] == rgb(128, 1, 2));
    CHECK(acc[2] == rgb(255, 255, 255));
    Pixel full = rgb(1, 2, 3);
    const Pixel newest = rgb(0, 7, 250);
    trail_blend(&full, &newest, 1, 256); // full weight: the frame itself
    CHECK(full == rgb(1, 7, 250));
}

TEST_CASE(
    "trail_still: each side is the maximum of its weighted frames, the newest at full weight") {
    const Frame from = 780, to = 920, every = 35; // frames 780, 815, 850, 885, 920
    const Still s = trail_still(test::default_demo(), from, to, every, false);
    REQUIRE(s.width == 640);
    REQUIRE(s.height == 212);
    const int weights[5] = {64, 112, 160, 208, 256}; // 256 - 192 * age / 4, oldest first
    for (int side = 0; side < 2; ++side) {
        CAPTURE(side);
        const EvalMode mode = side == 0 ? EvalMode::linear : EvalMode::spline;
        std::vector<std::unique_ptr<Framebuffer>> frames;
        for (Frame f = from; f <= to; f += every)
            frames.push_back(render(f, mode));
        int mismatches = 0, newest_shows = 0, ghost_shows = 0;
        for (int y = 0; y < kScreenH; ++y)
            for (int x = 0; x < kScreenW; ++x) {
                const std::size_t i = static_cast<std::size_t>(y * kScreenW + x);
                int expect[3] = {0, 0, 0};
                for (int k = 0; k < 5; ++k)
                    for (int c = 0; c < 3; ++c) {
                        const double v =
                            ((frames[static_cast<std::size_t>(k)]->color[i] >> (16 - 8 * c)) &
                             255u) *
                            weights[k] / 256.0;
                        expect[c] = std::max(expect[c], static_cast<int>(std::floor(v + 0.5)));
                    }
                const Pixel got = s.at(side * kScreenW + x, kStillLabelRows + y);
                mismatches += got != rgb(expect[0], expect[1], expect[2]);
                newest_shows += got == frames[4]->color[i];
                ghost_shows += got != frames[4]->color[i];
            }
        CHECK(mismatches == 0);
        // Most of the picture is the newest frame as it is; the ghosts are where
        // an older, fainter frame was brighter than it.
        CHECK(newest_shows > kScreenPixels / 2);
        CHECK(ghost_shows > 1000);
    }
    CHECK(label_pixels(s, 0) > 40);
    CHECK(label_pixels(s, 1) > 40);
    // The two sides differ: the paths move differently between keys.
    int differ = 0;
    for (int y = kStillLabelRows; y < s.height; ++y)
        for (int x = 0; x < kScreenW; ++x)
            differ += s.at(x, y) != s.at(x + kScreenW, y);
    CHECK(differ > 1000);
}

TEST_CASE("trail_still: an empty or too long a range is refused") {
    CHECK_THROWS(trail_still(test::default_demo(), 10, 9, 1, false));
    CHECK_THROWS(trail_still(test::default_demo(), 0, kMaxTrailFrames, 1, false)); // 65 frames
    int calls = 0;
    (void)trail_still(test::default_demo(), 0, 1, 1, false, [&calls] { ++calls; });
    CHECK(calls == 4); // two frames on each side
}
