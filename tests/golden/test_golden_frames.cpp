// The demo's golden frames: per scene its first fully faded-in frame, two
// more in spline and linear mode and a transition, then the Falcon look and a
// --compare frame, each compared bit for bit with tests/golden/<name>.png
// (and refused if it is nearly flat: see golden.hpp). KNOT_UPDATE_GOLDENS=1
// rewrites them. Scenes added to the scene table get theirs here too.
#include "tests/golden/golden.hpp"

#include "effects/demo.hpp"
#include "effects/stills.hpp"
#include "splines/track_file.hpp"

#include <doctest/doctest.h>

#include <memory>

namespace {

struct Case {
    std::string name;
    knot::Frame frame;
    knot::RenderOptions options;
    bool compare = false;
};

// The first frame of a scene where the fade has come up to full brightness
// (1.0): the scene itself is on screen, not the black or white of a fade.
knot::Frame visible_frame(const knot::TrackSet& set, const knot::SceneInfo& s) {
    const knot::Track& fade = set.tracks[static_cast<std::size_t>(set.find("fade"))];
    for (knot::Frame f = s.first; f <= s.last; ++f)
        if (knot::sample(fade, f, knot::EvalMode::spline)[0] == (1 << fade.q)) return f;
    return s.first;
}

std::vector<Case> cases(const knot::TrackSet& set) {
    std::vector<Case> out;
    const auto& scenes = knot::demo_scenes();
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const auto& s = scenes[i];
        const std::string base = "s" + std::to_string(i) + "_";
        const knot::Frame visible = visible_frame(set, s);
        const knot::Frame mid = s.first + (s.last - s.first) * 3 / 8; // between keys
        const knot::Frame late = s.first + (s.last - s.first) * 3 / 4;
        out.push_back({base + "visible_" + std::to_string(visible), visible, {}});
        for (auto mode : {knot::EvalMode::spline, knot::EvalMode::linear}) {
            const std::string m = mode == knot::EvalMode::spline ? "_spline" : "_linear";
            out.push_back({base + "mid_" + std::to_string(mid) + m, mid, {mode, false}});
            out.push_back({base + "late_" + std::to_string(late) + m, late, {mode, false}});
        }
        // The textured scenes in the Falcon look too: RGB565 and line doubling
        // over texels and environment maps.
        if (s.name == "tunnel" || s.name == "chrome")
            out.push_back(
                {base + "falcon_" + std::to_string(mid), mid, {knot::EvalMode::spline, true}});
        if (i + 1 < scenes.size()) // the last frames of a scene fade into the next
            out.push_back({base + "transition_" + std::to_string(s.last - 5), s.last - 5, {}});
    }
    const knot::Frame f = scenes[1].first + (scenes[1].last - scenes[1].first) / 2;
    out.push_back({"falcon_" + std::to_string(f), f, {knot::EvalMode::spline, true}});
    out.push_back({"compare_" + std::to_string(f), f, {}, true});
    return out;
}

knot::golden::Image to_image(const knot::Framebuffer& fb) {
    return {knot::kScreenW, knot::kScreenH,
            std::vector<std::uint32_t>(fb.color.begin(), fb.color.end())};
}

} // namespace

TEST_CASE("golden frames of the demo match bit for bit") {
    const auto parsed =
        knot::parse_track_file(knot::default_tracks_text(), knot::kDefaultTracksName);
    REQUIRE(parsed.ok());
    const auto demo = knot::make_demo(parsed.set);
    const auto list = cases(parsed.set);
    REQUIRE(list.size() >= 2 * knot::demo_scenes().size() + 2);
    auto fb = std::make_unique<knot::Framebuffer>();
    int failed = 0;
    for (const auto& c : list) {
        knot::golden::Image image;
        if (c.compare) {
            const knot::Still still = knot::compare_still(*demo, c.frame, false);
            image = {still.width, still.height, still.pixels};
        } else {
            knot::render_frame(*demo, c.frame, c.options, *fb);
            image = to_image(*fb);
        }
        const auto outcome =
            knot::golden::check(KNOT_GOLDEN_DIR, KNOT_GOLDEN_FAILURES_DIR, c.name, image);
        if (!outcome.ok) {
            ++failed;
            FAIL_CHECK(outcome.message);
        } else if (outcome.updated) {
            MESSAGE(outcome.message);
        }
    }
    CHECK(failed == 0);
}

TEST_CASE(
    "every scene's visible golden is its first frame at full brightness, soon after it starts") {
    const auto parsed =
        knot::parse_track_file(knot::default_tracks_text(), knot::kDefaultTracksName);
    REQUIRE(parsed.ok());
    const knot::Track& fade = parsed.set.tracks[static_cast<std::size_t>(parsed.set.find("fade"))];
    for (const auto& s : knot::demo_scenes()) {
        CAPTURE(s.name);
        const knot::Frame f = visible_frame(parsed.set, s);
        CHECK(f > s.first);
        CHECK(f <= s.first + 2 * knot::kFramesPerSecond);
        CHECK(knot::sample(fade, f, knot::EvalMode::spline)[0] == 1 << fade.q);
        CHECK(knot::sample(fade, f - 1, knot::EvalMode::spline)[0] != 1 << fade.q);
    }
}

TEST_CASE("one pixel changed in a rendered frame is exactly one difference from its golden") {
    const auto parsed =
        knot::parse_track_file(knot::default_tracks_text(), knot::kDefaultTracksName);
    REQUIRE(parsed.ok());
    const auto demo = knot::make_demo(parsed.set);
    const auto& s = knot::demo_scenes()[1];
    const knot::Frame mid = s.first + (s.last - s.first) * 3 / 8;
    auto fb = std::make_unique<knot::Framebuffer>();
    knot::render_frame(*demo, mid, {}, *fb);
    knot::golden::Image golden;
    std::string why;
    REQUIRE(knot::golden::load_png(std::string(KNOT_GOLDEN_DIR) + "/s1_mid_" + std::to_string(mid) +
                                       "_spline.png",
                                   golden, why));
    auto actual = to_image(*fb);
    REQUIRE(knot::golden::compare(golden, actual).pixels == 0);
    actual.px[160 + 100 * knot::kScreenW] ^= 0x010000u; // red channel off by one
    const auto d = knot::golden::compare(golden, actual);
    CHECK(d.pixels == 1);
    CHECK(d.max_channel == 1);
}
