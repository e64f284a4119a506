// The demo-independent pieces of the knot command: y4m conversion and layout,
// the progress line, the ordered job queue and the plot canvas.
#include "tools/frame_pipeline.hpp"
#include "tools/plot_canvas.hpp"
#include "tools/progress.hpp"
#include "tools/y4m.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace knot;
using namespace knot::cli;

TEST_CASE("rgb_to_yuv601: black, white, grey and the primaries") {
    CHECK(rgb_to_yuv601(0, 0, 0) == Yuv{16, 128, 128});
    CHECK(rgb_to_yuv601(255, 255, 255) == Yuv{235, 128, 128});
    CHECK(rgb_to_yuv601(128, 128, 128) == Yuv{126, 128, 128});
    CHECK(rgb_to_yuv601(255, 0, 0) == Yuv{82, 90, 240});
    CHECK(rgb_to_yuv601(0, 255, 0) == Yuv{144, 54, 34});
    CHECK(rgb_to_yuv601(0, 0, 255) == Yuv{41, 240, 110});
}

TEST_CASE("y4m header and frame sizes") {
    CHECK(y4m_header(320, 200, 50, Chroma::c444) == "YUV4MPEG2 W320 H200 F50:1 Ip A1:1 C444\n");
    CHECK(y4m_header(320, 200, 50, Chroma::c420jpeg) ==
          "YUV4MPEG2 W320 H200 F50:1 Ip A1:1 C420jpeg\n");
    CHECK(y4m_frame_size(320, 200, Chroma::c444) == 6 + 320 * 200 * 3);
    CHECK(y4m_frame_size(320, 200, Chroma::c420jpeg) == 6 + 320 * 200 + 2 * 160 * 100);
    CHECK(y4m_frame_size(3, 3, Chroma::c420jpeg) == 6 + 9 + 2 * 4);
}

TEST_CASE("y4m 4:4:4 frame: planes in order, one sample per pixel") {
    const Pixel px[4] = {rgb(255, 0, 0), rgb(0, 255, 0), rgb(0, 0, 255), rgb(255, 255, 255)};
    std::vector<std::uint8_t> out;
    append_y4m_frame(px, 2, 2, 2, Chroma::c444, out);
    const std::vector<std::uint8_t> expected = {'F', 'R', 'A', 'M', 'E', '\n', 82, 144, 41,
                                                235, 90,  54,  240, 128, 240,  34, 110, 128};
    CHECK(out == expected);
    CHECK(out.size() == y4m_frame_size(2, 2, Chroma::c444));
}

TEST_CASE("y4m 4:2:0 frame: chroma is the rounded mean of each 2x2 block, stride respected") {
    // A 4x2 image in a stride-5 buffer (the fifth column must be ignored).
    const Pixel W = rgb(255, 255, 255), K = rgb(0, 0, 0), R = rgb(255, 0, 0), X = rgb(1, 2, 3);
    const Pixel px[10] = {W, K, R, R, X, K, W, R, R, X};
    std::vector<std::uint8_t> out;
    append_y4m_frame(px, 4, 2, 5, Chroma::c420jpeg, out);
    REQUIRE(out.size() == y4m_frame_size(4, 2, Chroma::c420jpeg));
    const std::vector<std::uint8_t> luma(out.begin() + 6, out.begin() + 14);
    CHECK(luma == std::vector<std::uint8_t>{235, 16, 82, 82, 16, 235, 82, 82});
    // Block 0 averages to grey 128 (rounded from 127.5), block 1 is pure red.
    CHECK(out[14] == rgb_to_yuv601(128, 128, 128).u);
    CHECK(out[15] == 90);
    CHECK(out[16] == rgb_to_yuv601(128, 128, 128).v);
    CHECK(out[17] == 240);
}

TEST_CASE("progress_line: bar, counts and percentage") {
    CHECK(progress_line(5, 10, 10) == "[#####     ]  5/10 frames  50%");
    CHECK(progress_line(0, 3000, 4) == "[    ]    0/3000 frames   0%");
    CHECK(progress_line(3000, 3000, 4, 301.6) == "[####] 3000/3000 frames 100%  302 fps");
    CHECK(progress_line(3, 4, 4, -1, "frames of sound") == "[### ] 3/4 frames of sound  75%");
}

TEST_CASE("run_ordered: every item once, consumed in order, never more than the window in flight") {
    for (int jobs : {1, 2, 4}) {
        CAPTURE(jobs);
        const int window = 3;
        std::atomic<std::int64_t> consumed{0};
        std::atomic<bool> window_exceeded{false};
        std::atomic<int> bad_worker{0};
        std::vector<std::int64_t> order;
        run_ordered(
            jobs, 200, window,
            [&](int worker, std::int64_t index) {
                if (index - consumed.load() >= window) window_exceeded = true;
                if (worker < 0 || worker >= jobs) ++bad_worker;
                return std::vector<std::uint8_t>{static_cast<std::uint8_t>(index & 255),
                                                 static_cast<std::uint8_t>(index >> 8)};
            },
            [&](std::int64_t index, std::vector<std::uint8_t>& bytes) {
                CHECK(bytes.size() == 2);
                CHECK(bytes[0] + 256 * bytes[1] == index);
                order.push_back(index);
                ++consumed;
            });
        CHECK(!window_exceeded.load());
        CHECK(bad_worker.load() == 0);
        REQUIRE(order.size() == 200);
        bool in_order = true;
        for (std::size_t i = 0; i < order.size(); ++i)
            in_order = in_order && order[i] == static_cast<std::int64_t>(i);
        CHECK(in_order);
    }
}

TEST_CASE("run_ordered: the first error stops the run and is rethrown") {
    std::vector<std::int64_t> seen;
    CHECK_THROWS_WITH(
        run_ordered(
            2, 1000, 4,
            [](int, std::int64_t index) {
                if (index == 37) throw std::runtime_error("frame 37 failed");
                return std::vector<std::uint8_t>{};
            },
            [&](std::int64_t index, std::vector<std::uint8_t>&) { seen.push_back(index); }),
        "frame 37 failed");
    CHECK(seen.size() <= 37);
    std::int64_t sink_calls = 0;
    CHECK_THROWS_WITH(run_ordered(
                          2, 1000, 4, [](int, std::int64_t) { return std::vector<std::uint8_t>{}; },
                          [&](std::int64_t index, std::vector<std::uint8_t>&) {
                              ++sink_calls;
                              if (index == 5) throw std::runtime_error("disk full");
                          }),
                      "disk full");
    CHECK(sink_calls == 6);
}

TEST_CASE("Canvas: lines, rectangles and clipping") {
    Canvas c(20, 10, rgb(0, 0, 0));
    c.line(0, 0, 9, 9, rgb(255, 0, 0));
    int red = 0;
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 20; ++x)
            red += c.at(x, y) == rgb(255, 0, 0);
    CHECK(red == 10);
    CHECK(c.at(4, 4) == rgb(255, 0, 0));
    CHECK(c.at(5, 4) == rgb(0, 0, 0));

    c.line(19, 0, 10, 3, rgb(0, 255, 0)); // shallow, right to left
    CHECK(c.at(19, 0) == rgb(0, 255, 0));
    CHECK(c.at(10, 3) == rgb(0, 255, 0));

    c.fill_rect(15, 5, 100, 100, rgb(0, 0, 255)); // clipped to 5 x 5
    int blue = 0;
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 20; ++x)
            blue += c.at(x, y) == rgb(0, 0, 255);
    CHECK(blue == 25);

    c.line(-50, -50, 100, 100, rgb(9, 9, 9)); // runs off both ends without harm
    CHECK(c.at(7, 7) == rgb(9, 9, 9));

    Canvas o(5, 4, 0);
    o.rect_outline(0, 0, 5, 4, 1);
    int edge = 0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x)
            edge += o.at(x, y) == 1;
    CHECK(edge == 14);
}

TEST_CASE("Canvas: text draws inside its measured box, scaled") {
    CHECK(text_width("") == 0);
    const int w1 = text_width("12"), h1 = text_height("12");
    CHECK(w1 > 0);
    CHECK(h1 > 0);
    for (int scale : {1, 2}) {
        Canvas c(100, 40, 0);
        c.text(3, 4, "12", rgb(255, 255, 255), scale);
        int minx = 1000, maxx = -1, miny = 1000, maxy = -1, lit = 0;
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 100; ++x)
                if (c.at(x, y) != 0) {
                    ++lit;
                    minx = std::min(minx, x);
                    maxx = std::max(maxx, x);
                    miny = std::min(miny, y);
                    maxy = std::max(maxy, y);
                }
        CHECK(lit > 0);
        CHECK(minx >= 3);
        CHECK(miny >= 4);
        CHECK(maxx < 3 + w1 * scale);
        CHECK(maxy < 4 + h1 * scale);
    }
    Canvas a(100, 40, 0), b(100, 40, 0);
    a.text(0, 0, "1", 1);
    b.text(0, 0, "7", 1);
    bool differ = false;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 100; ++x)
            differ = differ || a.at(x, y) != b.at(x, y);
    CHECK(differ);
}
