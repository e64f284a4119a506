// The player without a window: its clocks, seeking, pausing, reloading,
// screenshots, messages that fade, and the HUD's lines.
#include "tests/tools/tools_test_util.hpp"
#include "tools/player_state.hpp"

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <fcntl.h>
#include <unistd.h>

using namespace knot;
using namespace knot::cli;
using namespace knot::test;

namespace {

// A counter the test moves by hand: 1000 ticks a second.
struct FakeTime {
    std::uint64_t ticks = 0;
};

WallClock fake_clock(FakeTime& t) {
    return WallClock([&t] { return t.ticks; }, 1000);
}

// Sends stderr to /dev/null while it lives.
struct QuietStderr {
    int saved = ::dup(2);
    QuietStderr() {
        std::fflush(stderr);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 2);
        ::close(null);
    }
    ~QuietStderr() {
        std::fflush(stderr);
        ::dup2(saved, 2);
        ::close(saved);
    }
};

PlayerState state_for(const std::string& tracks = "") {
    PlayArgs args;
    args.tracks = tracks;
    return make_player_state(args);
}

bool has_message(const PlayerState& s, const std::string& part, bool error) {
    for (const Message& m : s.messages)
        if (m.error == error && m.text.find(part) != std::string::npos) return true;
    return false;
}

} // namespace

TEST_CASE("player: the wall clock steps whole 50 Hz frames, pauses, caps a stall at one second and "
          "wraps") {
    FakeTime t;
    WallClock clock = fake_clock(t);
    PlayerState s = state_for();
    const Frame count = demo_frame_count();
    t.ticks += 1000; // one second
    advance(s, clock);
    CHECK(s.frame == 50);
    t.ticks += 19; // 0.95 frames: not yet a frame
    advance(s, clock);
    CHECK(s.frame == 50);
    t.ticks += 1; // now exactly one frame since
    advance(s, clock);
    CHECK(s.frame == 51);

    apply(s, Action::toggle_pause, clock, 0);
    CHECK(s.paused);
    t.ticks += 5000;
    advance(s, clock);
    CHECK(s.frame == 51);
    apply(s, Action::toggle_pause, clock, 0);
    CHECK(!s.paused);
    advance(s, clock); // the paused time is not made up afterwards
    CHECK(s.frame == 51);

    t.ticks += 10000; // a ten-second stall catches up one second only
    advance(s, clock);
    CHECK(s.frame == 101);

    s.frame = count - 2;
    t.ticks += 60; // three frames: the last one, then 0 and 1
    advance(s, clock);
    CHECK(s.frame == 1);
}

TEST_CASE("player: seeking by a second or a frame clamps to the demo and steps pause") {
    FakeTime t;
    WallClock clock = fake_clock(t);
    PlayerState s = state_for();
    const Frame last = demo_frame_count() - 1;
    apply(s, Action::forward_second, clock, 0);
    CHECK(s.frame == 50);
    apply(s, Action::back_second, clock, 0);
    apply(s, Action::back_second, clock, 0);
    CHECK(s.frame == 0);
    apply(s, Action::step_forward, clock, 0);
    CHECK(s.frame == 1);
    CHECK(s.paused);
    apply(s, Action::step_back, clock, 0);
    apply(s, Action::step_back, clock, 0);
    CHECK(s.frame == 0);
    s.frame = last - 10;
    apply(s, Action::forward_second, clock, 0);
    CHECK(s.frame == last);
    CHECK(!apply(s, Action::quit, clock, 0));
    CHECK(s.quit);
    CHECK(apply(s, Action::toggle_fullscreen, clock, 0)); // the window's job
}

TEST_CASE("player: an external clock sets the frame and hears of seeks") {
    ExternalClock clock;
    PlayerState s = state_for();
    advance(s, clock);
    CHECK(s.frame == 0); // no position yet: stays put
    clock.position = 1234;
    advance(s, clock);
    CHECK(s.frame == 1234);
    clock.position = demo_frame_count() + 99;
    advance(s, clock);
    CHECK(s.frame == demo_frame_count() - 1);
    apply(s, Action::back_second, clock, 0);
    REQUIRE(clock.requested.has_value());
    CHECK(*clock.requested == demo_frame_count() - 51);
}

TEST_CASE("player: messages show, fade out over a second, then expire") {
    ExternalClock clock;
    PlayerState s = state_for();
    apply(s, Action::toggle_interp, clock, 1000);
    REQUIRE(s.messages.size() == 1);
    CHECK(s.messages[0].text == "linear (L: back to spline)");
    CHECK(!s.messages[0].error);
    CHECK(s.mode == EvalMode::linear);
    const Message& m = s.messages[0];
    CHECK(message_alpha(m, 1000) == 256);
    CHECK(message_alpha(m, 1000 + kNoteHoldMs - 1) == 256);
    CHECK(message_alpha(m, 1000 + kNoteHoldMs + kFadeMs / 2) == 128);
    CHECK(message_alpha(m, 1000 + kNoteHoldMs + kFadeMs) == 0);
    CHECK(!messages_fading(s, 1000 + kNoteHoldMs - 1));
    CHECK(messages_fading(s, 1000 + kNoteHoldMs + 10));
    CHECK(!expire_messages(s, 1000 + kNoteHoldMs + kFadeMs - 1));
    CHECK(s.messages.size() == 1);
    CHECK(expire_messages(s, 1000 + kNoteHoldMs + kFadeMs));
    CHECK(s.messages.empty());

    // L, F and R each leave a note with the HUD off; H itself needs none.
    apply(s, Action::toggle_falcon, clock, 0);
    CHECK(has_message(s, "falcon look on", false));
    apply(s, Action::toggle_hud, clock, 0);
    CHECK(s.messages.size() == 1);
    // R with no --tracks file says why nothing happened.
    apply(s, Action::reload, clock, 0);
    CHECK(has_message(s, "no --tracks file", true));

    // A faded message changes the picture: the box is drawn at full strength,
    // then blended halfway into the frame, then gone.
    s.messages.clear();
    post(s, "note", false, 0);
    auto full = std::make_unique<Framebuffer>(), half = std::make_unique<Framebuffer>(),
         none = std::make_unique<Framebuffer>(), bare = std::make_unique<Framebuffer>();
    compose(s, 0, *full);
    compose(s, kNoteHoldMs + kFadeMs / 2, *half);
    compose(s, kNoteHoldMs + kFadeMs, *none);
    s.messages.clear();
    compose(s, 0, *bare);
    const std::size_t corner =
        static_cast<std::size_t>((kScreenH - 1) * kScreenW); // bottom-left pixel
    CHECK(full->color[corner] == rgb(0, 0, 40));
    const Pixel under = bare->color[corner];
    auto mid = [](int a, int b) { return a + (((b - a) * 128) >> 8); };
    CHECK(half->color[corner] == rgb(mid(static_cast<int>(under >> 16 & 255), 0),
                                     mid(static_cast<int>(under >> 8 & 255), 0),
                                     mid(static_cast<int>(under & 255), 40)));
    CHECK(none->color == bare->color);
}

TEST_CASE("player: reload keeps the last good tracks and shows the first errors and their count") {
    const std::string dir = fresh_dir("player_reload");
    const std::string path = dir + "/demo.tracks";
    const std::string good = std::string(default_tracks_text());
    write_text(path, good);
    ExternalClock clock;
    PlayerState s = state_for(path);
    const Demo* before = s.loaded.demo.get();

    // Four broken keys, two errors each ("1000 banana": no values, and an unknown interpolation).
    std::vector<std::string> lines = split_lines(good);
    int broken = 0;
    for (std::size_t i = 0; i < lines.size() && broken < 4; ++i)
        if (lines[i].rfind("  ", 0) == 0 && i > 0 && lines[i - 1].rfind("track ", 0) == 0) {
            lines[i] = "  1000 banana";
            ++broken;
        }
    REQUIRE(broken == 4);
    write_text(path, join_lines(lines));
    LoadOutcome expected = load_demo(path);
    REQUIRE(expected.errors.size() >= 4);
    {
        QuietStderr quiet; // the reload prints every error there
        apply(s, Action::reload, clock, 0);
    }
    CHECK(s.loaded.demo.get() == before); // still the last good tracks
    REQUIRE(s.messages.size() == static_cast<std::size_t>(kReloadErrorsShown) + 1);
    for (int i = 0; i < kReloadErrorsShown; ++i) {
        CHECK(s.messages[static_cast<std::size_t>(i)].text ==
              expected.errors[static_cast<std::size_t>(i)]);
        CHECK(s.messages[static_cast<std::size_t>(i)].error);
    }
    const std::size_t n = expected.errors.size();
    CHECK(s.messages.back().text == std::to_string(n) + " errors (" + std::to_string(n - 3) +
                                        " more on stderr); still playing the last good tracks");

    // A good file again: loaded, the errors gone, a note says so.
    write_text(path, good);
    apply(s, Action::reload, clock, 10);
    CHECK(s.loaded.demo.get() != before);
    REQUIRE(s.messages.size() == 1);
    CHECK(s.messages[0].text == "reloaded " + path);
    CHECK(!s.messages[0].error);
}

TEST_CASE("player: the track file is watched: a new modification time reloads it, at most every "
          "quarter second; a file gone keeps the last good tracks") {
    const std::string dir = fresh_dir("player_watch");
    const std::string path = dir + "/demo.tracks";
    const std::string good = std::string(default_tracks_text());
    write_text(path, good);
    namespace fs = std::filesystem;
    const fs::file_time_type t0 = fs::last_write_time(path);
    PlayerState s = state_for(path);
    const Demo* first = s.loaded.demo.get();

    watch_tracks(s, 250); // unchanged: nothing
    CHECK(s.loaded.demo.get() == first);
    CHECK(s.messages.empty());

    // The same bytes with a new time (an editor's save): reloaded, but not
    // before a quarter second has passed since the last look.
    fs::last_write_time(path, t0 + std::chrono::seconds(1));
    watch_tracks(s, 499);
    CHECK(s.loaded.demo.get() == first);
    watch_tracks(s, 500);
    const Demo* second = s.loaded.demo.get();
    CHECK(second != first);
    REQUIRE(s.messages.size() == 1);
    CHECK(s.messages[0].text == "reloaded " + path);
    watch_tracks(s, 750); // nothing new
    CHECK(s.loaded.demo.get() == second);
    CHECK(s.messages.size() == 1);

    // Removed (an editor that writes a new file and renames it has a moment
    // without one): an error, the tracks stay; back again: reloaded.
    fs::remove(path);
    {
        QuietStderr quiet;
        watch_tracks(s, 1000);
    }
    CHECK(s.loaded.demo.get() == second);
    // The error, then what plays (after the earlier note, still showing).
    REQUIRE(s.messages.size() == 3);
    CHECK(s.messages[1].text ==
          path + ": error: cannot read the track file: No such file or directory");
    CHECK(s.messages[2].text == "1 error; still playing the last good tracks");
    CHECK(s.messages[1].error);
    CHECK(s.messages[2].error);
    write_text(path, good);
    watch_tracks(s, 1250);
    CHECK(s.loaded.demo.get() != second);
    CHECK(s.messages.back().text == "reloaded " + path);
    CHECK_FALSE(s.messages.back().error);
}

TEST_CASE("player: S saves under the shots folder, creating it, and names the full path") {
    const std::string dir = fresh_dir("player_shots");
    PlayArgs args;
    args.shots = dir + "/deeper/shots";
    PlayerState s = make_player_state(args);
    s.frame = 123;
    ExternalClock clock;
    apply(s, Action::screenshot, clock, 0);
    const std::string file = dir + "/deeper/shots/knot_00123.png";
    CHECK(exists(file));
    REQUIRE(s.messages.size() == 1);
    CHECK(s.messages[0].text ==
          "saved " + std::filesystem::absolute(file).lexically_normal().string());
    CHECK(s.messages[0].text.find("saved /") == 0);

    PlayerState d = state_for();
    CHECK(d.shots_dir == "out/screenshots");

    // A folder that cannot be made (a file where a folder should be): why,
    // not the PNG's "No such file or directory".
    write_text(dir + "/file", "in the way");
    PlayArgs blocked;
    blocked.shots = dir + "/file/sub";
    PlayerState b = make_player_state(blocked);
    b.frame = 7;
    apply(b, Action::screenshot, clock, 0);
    REQUIRE(b.messages.size() == 1);
    CHECK(b.messages[0].error);
    CHECK(b.messages[0].text ==
          "cannot write " + dir + "/file/sub: " + dir + "/file is a file, not a folder");
}

TEST_CASE("player: the HUD shows angles in degrees, as track files write them") {
    PlayerState s = state_for();
    s.frame = 850; // a key of torus.rot: 120 50 0 degrees
    s.hud = true;
    const std::vector<std::string> lines = hud_lines(s);
    // The stored value is the nearest binary angle unit (65536 a turn).
    auto deg = [](double d) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3f", std::round(d * 65536.0 / 360.0) * 360.0 / 65536.0);
        return std::string(buf);
    };
    const std::string want = "torus.rot " + deg(120) + " " + deg(50) + " " + deg(0) + " deg";
    CHECK(want == "torus.rot 119.998 49.999 0.000 deg");
    bool found = false;
    for (const std::string& l : lines)
        found |= l == want;
    CHECK(found);
    CHECK(lines[0] == "frame 850/" + std::to_string(demo_frame_count() - 1));
    CHECK(lines[1] == "scene torus");
}

TEST_CASE("--frames counts each demo frame once while playing, and a paused frame once a frame "
          "period") {
    // Playing: a frame held past 20 ms (timer jitter, an audio device's
    // chunks of 85 ms) is still one frame. Frames 0, 1, 2 over 200 ms.
    ShownFrames playing;
    for (long long ms = 0; ms < 200; ++ms)
        playing.update(static_cast<Frame>(ms < 90 ? 0 : ms < 175 ? 1 : 2), false, ms);
    CHECK(playing.count == 3);
    // Nothing presented yet: nothing counted, paused or not.
    ShownFrames none;
    for (long long ms = 0; ms < 100; ++ms)
        none.update(-1, true, ms);
    CHECK(none.count == 0);
    // Paused on frame 7 for 100 ms (loop turns every millisecond): the frame
    // once, then once each 20 ms after it: at 20, 40, 60, 80 and 100 ms.
    ShownFrames paused;
    for (long long ms = 0; ms <= 100; ++ms)
        paused.update(7, true, ms);
    CHECK(paused.count == 6);
    // Resumed: the next frame counts once, a held one no more.
    paused.update(8, false, 101);
    paused.update(8, false, 150);
    CHECK(paused.count == 7);
}
