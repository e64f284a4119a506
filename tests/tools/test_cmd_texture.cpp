// --texture NAME=FILE.png on knot render and knot play: a PNG the test
// writes replaces a scene's texture with exactly the predicted effect, and
// every bad value fails with one line before the first frame.
#include "effects/demo.hpp"
#include "engine/png.hpp"
#include "tests/support/files.hpp"
#include "tests/tools/image.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace knot::test;

namespace {

// A size x size PNG of one colour (or w x h when not square).
std::string one_colour_png(const std::string& path, int w, int h, knot::Pixel colour) {
    const std::vector<knot::Pixel> px(static_cast<std::size_t>(w) * h, colour);
    knot::write_png(path, px.data(), w, h, w);
    return path;
}

const knot::SceneInfo& scene(const std::string& name) {
    for (const knot::SceneInfo& s : knot::demo_scenes())
        if (s.name == name) return s;
    FAIL("no scene " << name);
    return knot::demo_scenes().front();
}

std::string frame_file(const std::string& dir, int f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "/frame_%05d.png", f);
    return dir + buf;
}

} // namespace

TEST_CASE("--help of play and render lists every texture slot") {
    REQUIRE(knot::demo_texture_slots().size() >= 3);
    for (const char* cmd : {"play --help", "render --help"}) {
        CAPTURE(cmd);
        const auto r = run_knot(cmd, "texture_help");
        CHECK(r.status == 0);
        for (const knot::TextureSlot& t : knot::demo_texture_slots()) {
            CHECK(r.out.find(t.name + ": " + t.what) != std::string::npos);
        }
    }
}

TEST_CASE("render --texture tunnel.wall: a wall of the fog's own colour leaves only that colour") {
    // The tunnel clears to rgb(2, 0, 10) and fogs its unlit wall toward the
    // same colour: a wall of exactly that colour mixed with it, at any fog
    // weight, is that colour, so the whole (fully faded-in) frame is one colour.
    const knot::Pixel dark = knot::rgb(2, 0, 10);
    const std::string dir = fresh_dir("texture_tunnel");
    const std::string png = one_colour_png(dir + "/dark.png", 4, 4, dark);
    const knot::SceneInfo& s = scene("tunnel");
    const int f = (s.first + s.last) / 2;
    const std::string range = " --from " + std::to_string(f) + " --to " + std::to_string(f);

    const auto own = run_knot("render --out '" + dir + "/own'" + range, "texture_tunnel_own");
    REQUIRE(own.status == 0);
    CHECK(distinct_colours(load_png(frame_file(dir + "/own", f))) > 100); // the XOR wall

    const auto mine =
        run_knot("render --out '" + dir + "/mine'" + range + " --texture tunnel.wall='" + png + "'",
                 "texture_tunnel_mine");
    REQUIRE(mine.status == 0);
    CHECK(mine.err == "");
    const Image img = load_png(frame_file(dir + "/mine", f));
    CHECK(distinct_colours(img) == 1);
    CHECK(img.at(160, 100) == dark);

    // A white wall: unlit, so a texel reaches the screen as it is where the
    // fog has not begun (walls nearer than 5 units: the screen's corners,
    // under 3 units from a camera inside a tube of radius 2); never brighter
    // than white and never darker than the fog anywhere.
    const std::string white = one_colour_png(dir + "/white.png", 8, 8, knot::rgb(255, 255, 255));
    const auto lit = run_knot("render --out '" + dir + "/white'" + range +
                                  " --texture tunnel.wall='" + white + "'",
                              "texture_tunnel_white");
    REQUIRE(lit.status == 0);
    const Image w = load_png(frame_file(dir + "/white", f));
    CHECK(w.at(0, 0) == knot::rgb(255, 255, 255));
    CHECK(w.at(319, 199) == knot::rgb(255, 255, 255));
    for (std::uint32_t p : w.px) {
        // Each channel between the fog's and white: r >= 2, g >= 0, b >= 10.
        CHECK(((p >> 16) & 255) >= 2);
        CHECK((p & 255) >= 10);
    }
}

TEST_CASE("--texture errors: one line, exit 2 for usage and 1 for files, nothing written") {
    const std::string dir = fresh_dir("texture_errors");
    const std::string ok = one_colour_png(dir + "/ok.png", 4, 4, knot::rgb(1, 2, 3));
    const std::string three = one_colour_png(dir + "/three.png", 3, 3, knot::rgb(1, 2, 3));
    const std::string wide = one_colour_png(dir + "/wide.png", 8, 4, knot::rgb(1, 2, 3));
    write_text(dir + "/text.png", "not a PNG at all\n");
    write_text(dir + "/empty.png", "");
    const std::string out = dir + "/frames";
    struct Case {
        std::string value;
        int status;
        std::string err;
    };
    const std::vector<Case> cases = {
        {"'" + dir + "/ok.png'", 2,
         "knot: --texture '" + ok +
             "': expected NAME=FILE.png (NAME one of morph.checks, tunnel.wall, chrome.map) "
             "(see knot render --help)"},
        {"nosuch.slot='" + ok + "'", 2,
         "knot: --texture: the demo has no texture 'nosuch.slot' (one of morph.checks, "
         "tunnel.wall, chrome.map) "
         "(see knot render --help)"},
        {"tunnel.wall=", 2,
         "knot: --texture 'tunnel.wall=': expected NAME=FILE.png (NAME one of morph.checks, "
         "tunnel.wall, "
         "chrome.map) (see knot render --help)"},
        {"''", 2, "knot: empty value for --texture (see knot render --help)"},
        {"tunnel.wall='" + dir + "/missing.png'", 1,
         "knot: " + dir + "/missing.png: cannot read the texture file: No such file or directory"},
        {"tunnel.wall='" + dir + "'", 1,
         "knot: " + dir + ": cannot read the texture file: it is a folder"},
        {"tunnel.wall=/dev/zero", 1,
         "knot: /dev/zero: cannot read the texture file: it is not a regular file"},
        {"tunnel.wall=/proc/self/status", 1,
         "knot: /proc/self/status: cannot read the texture file: it is a kernel file (/proc, "
         "/sys), "
         "not a texture file"},
        {"tunnel.wall='" + dir + "/empty.png'", 1,
         "knot: " + dir + "/empty.png: the texture file is empty"},
        {"tunnel.wall='" + dir + "/text.png'", 1, "knot: " + dir + "/text.png: not a readable PNG"},
        {"tunnel.wall='" + three + "'", 1,
         "knot: " + three +
             ": a texture must be square with a power-of-two side of 1 to 1024 texels, not 3x3"},
        {"chrome.map='" + wide + "'", 1,
         "knot: " + wide +
             ": a texture must be square with a power-of-two side of 1 to 1024 texels, not 8x4"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.value);
        const auto r = run_knot("render --out '" + out + "' --from 0 --to 0 --texture " + c.value,
                                "texture_bad");
        CHECK(r.status == c.status);
        CHECK(r.out == "");
        CHECK(line_count(r.err) == 1);
        CHECK(r.err.rfind(c.err, 0) == 0); // stb's own reason may follow "not a readable PNG"
        CHECK(!exists(out));
    }
    const auto twice =
        run_knot("render --out '" + out + "' --from 0 --to 0 --texture tunnel.wall='" + ok +
                     "' --texture tunnel.wall='" + ok + "'",
                 "texture_twice");
    CHECK(twice.status == 2);
    CHECK(twice.err == "knot: --texture: 'tunnel.wall' given twice (see knot render --help)\n");
    CHECK(!exists(out));
    // play checks the same before it opens a window (none is needed to fail).
    const auto play =
        run_knot_env("env -u DISPLAY -u WAYLAND_DISPLAY",
                     "play --frames 1 --texture nosuch.slot='" + ok + "'", "texture_play");
    CHECK(play.status == 2);
    CHECK(
        play.err ==
        "knot: --texture: the demo has no texture 'nosuch.slot' (one of morph.checks, tunnel.wall, "
        "chrome.map) (see knot play --help)\n");
    const auto play_file =
        run_knot_env("env -u DISPLAY -u WAYLAND_DISPLAY",
                     "play --frames 1 --texture tunnel.wall='" + three + "'", "texture_play_file");
    CHECK(play_file.status == 1);
    CHECK(play_file.err ==
          "knot: " + three +
              ": a texture must be square with a power-of-two side of 1 to 1024 texels, not 3x3\n");
}
