// The golden comparison itself: it must see a single changed pixel, refuse a
// golden of the wrong size, and fail on a missing or corrupt golden.
#include "tests/golden/golden.hpp"
#include "tests/support/files.hpp"

#include "engine/png.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

knot::golden::Image pattern(int w, int h) {
    knot::golden::Image img{w, h, std::vector<std::uint32_t>(static_cast<std::size_t>(w * h))};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.px[static_cast<std::size_t>(y * w + x)] = static_cast<std::uint32_t>(
                ((x * 7) & 255) << 16 | ((y * 5) & 255) << 8 | ((x + y) & 255));
    return img;
}

std::string dir(const std::string& leaf) {
    const std::string d = knot::test::output_dir() + "/golden_harness/" + leaf;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

} // namespace

TEST_CASE("one changed pixel is exactly one difference, with its channel delta") {
    const auto a = pattern(320, 200);
    auto b = a;
    b.px[200 * 160 + 17] ^= 0x000400u; // green channel differs by 4
    const auto d = knot::golden::compare(a, b);
    CHECK(d.pixels == 1);
    CHECK(d.max_channel == 4);
    CHECK(knot::golden::compare(a, a).pixels == 0);
    const auto diff = knot::golden::diff_image(a, b);
    CHECK(diff.px[200 * 160 + 17] == 0xff0000u);
    CHECK(diff.px[0] != 0xff0000u);
}

TEST_CASE("check: identical passes, one pixel off fails and writes the three images") {
    if (std::getenv("KNOT_UPDATE_GOLDENS")) return; // the harness tests compare, they do not update
    const std::string golden = dir("golden"), failures = dir("failures");
    const auto a = pattern(320, 200);
    knot::write_png(golden + "/frame.png", a.px.data(), a.w, a.h, a.w);
    CHECK(knot::golden::check(golden, failures, "frame", a).ok);
    auto b = a;
    b.px[5] = 0;
    const auto out = knot::golden::check(golden, failures, "frame", b);
    CHECK_FALSE(out.ok);
    CHECK(out.message.rfind("frame: 1 pixels differ, largest channel difference ", 0) == 0);
    CHECK(std::filesystem::exists(failures + "/frame_expected.png"));
    CHECK(std::filesystem::exists(failures + "/frame_actual.png"));
    knot::golden::Image diff;
    std::string why;
    REQUIRE(knot::golden::load_png(failures + "/frame_diff.png", diff, why));
    CHECK(diff.px[5] == 0xff0000u);
}

TEST_CASE("a golden of another size, a missing one and a corrupt one all fail") {
    if (std::getenv("KNOT_UPDATE_GOLDENS")) return;
    const std::string golden = dir("golden2"), failures = dir("failures2");
    const auto small = pattern(160, 100);
    knot::write_png(golden + "/small.png", small.px.data(), small.w, small.h, small.w);
    const auto big = pattern(320, 200);
    const auto sized = knot::golden::check(golden, failures, "small", big);
    CHECK_FALSE(sized.ok);
    CHECK(sized.message == "small: golden is 160x100, the frame is 320x200");
    const auto missing = knot::golden::check(golden, failures, "absent", big);
    CHECK_FALSE(missing.ok);
    CHECK(missing.message.find("is missing") != std::string::npos);
    std::ofstream(golden + "/corrupt.png") << "not a png at all";
    const auto corrupt = knot::golden::check(golden, failures, "corrupt", big);
    CHECK_FALSE(corrupt.ok);
    CHECK(corrupt.message.find("is not a readable PNG") != std::string::npos);
}

TEST_CASE("a flat frame is refused as a golden unless the test says it is intended") {
    const std::string golden = dir("golden3"), failures = dir("failures3");
    knot::golden::Image flat{320, 200, std::vector<std::uint32_t>(320 * 200, 0x102030u)};
    const auto refused = knot::golden::check(golden, failures, "flat", flat);
    CHECK_FALSE(refused.ok);
    CHECK(refused.message ==
          "flat: the frame has 1 distinct colour (at least 8 for a golden): pick a frame where the "
          "scene is visible, or state Content::flat_intended");
    CHECK_FALSE(std::filesystem::exists(golden + "/flat.png")); // not written, even when updating

    // Seven colours are still too few; eight are a picture.
    for (std::uint32_t i = 0; i < 7; ++i)
        flat.px[i] = i;
    CHECK(knot::golden::distinct_colors(flat) == 8);
    flat.px[6] = 0x102030u;
    CHECK(knot::golden::distinct_colors(flat) == 7);
    CHECK_FALSE(knot::golden::check(golden, failures, "flat", flat).ok);

    if (std::getenv("KNOT_UPDATE_GOLDENS")) return;
    const knot::golden::Image white{4, 4, std::vector<std::uint32_t>(16, 0xffffffu)};
    knot::write_png(golden + "/white.png", white.px.data(), white.w, white.h, white.w);
    CHECK_FALSE(knot::golden::check(golden, failures, "white", white).ok);
    CHECK(
        knot::golden::check(golden, failures, "white", white, knot::golden::Content::flat_intended)
            .ok);
}
