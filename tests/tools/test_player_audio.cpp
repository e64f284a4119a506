// The player's audio clock with a fake device: the frame on screen is the
// frame whose samples the device plays, through seeks, steps, pauses, L,
// reloads and the wrap at the end; the samples queued are the soundtrack's own
// (a second soundtrack made here renders the expected frames); with no device
// the 50 Hz wall clock plays and says so once. The HUD's beat and row.
#include "engine/synth.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/audio_clock.hpp"
#include "tools/player_state.hpp"
#include "tools/soundtrack.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

using namespace knot;
using namespace knot::cli;
using namespace knot::test;

namespace {

constexpr std::uint64_t kFrame = synth::kSamplesPerFrame; // stereo samples a frame

// A device that plays only when told to, and keeps everything it was given.
struct FakeDevice final : AudioDevice {
    std::vector<std::int16_t> pending; // queued, not yet played
    std::vector<std::int16_t> given;   // every value queued since the test last cleared it
    std::uint64_t taken = 0;
    bool paused = false;
    int clears = 0;

    std::uint64_t played() override { return taken; }
    void queue(const std::int16_t* values, std::size_t count) override {
        pending.insert(pending.end(), values, values + count);
        given.insert(given.end(), values, values + count);
    }
    void clear() override {
        pending.clear();
        ++clears;
    }
    void pause(bool p) override { paused = p; }

    // The device plays n stereo samples: none while paused, no more than queued.
    void play(std::uint64_t n) {
        if (paused) return;
        n = std::min<std::uint64_t>(n, pending.size() / 2);
        pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(2 * n));
        taken += n;
    }
    std::size_t pending_frames() const { return pending.size() / synth::kFrameValues; }
};

// Frames first..first+n-1 (wrapping at the demo's end) of a soundtrack made
// here from the same demo and mode: what the device must have been given.
std::vector<std::int16_t> expected(const PlayerState& s, Frame first, int n) {
    const std::unique_ptr<Soundtrack> ref = make_soundtrack(*s.loaded.demo, s.mode, "");
    std::vector<std::int16_t> pcm(static_cast<std::size_t>(n) * synth::kFrameValues);
    for (int i = 0; i < n; ++i)
        ref->render_frame((first + i) % s.frame_count,
                          pcm.data() + static_cast<std::size_t>(i) * synth::kFrameValues);
    return pcm;
}

struct Rig {
    PlayerState s;
    FakeDevice dev;
    std::unique_ptr<ClockSource> clock;
    explicit Rig(const std::string& tracks = "") : s(make_player_state(args_for(tracks))) {}
    static PlayArgs args_for(const std::string& tracks) {
        PlayArgs a;
        a.tracks = tracks;
        return a;
    }
    void start(Frame at) {
        s.frame = at;
        clock = player_clock(
            s, &dev, "", [] { return std::uint64_t{0}; }, 1000, 0);
    }
    void step() { advance(s, *clock); }
};

const int kQueued = kAudioFramesAhead + 1; // the frame playing and those ahead of it

// Sends stderr to a file while it lives; text() is what was written.
struct CaptureStderr {
    std::string path;
    int saved = ::dup(2);
    explicit CaptureStderr(const std::string& p) : path(p) {
        std::fflush(stderr);
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 2);
        ::close(fd);
    }
    ~CaptureStderr() { restore(); }
    void restore() {
        if (saved < 0) return;
        std::fflush(stderr);
        ::dup2(saved, 2);
        ::close(saved);
        saved = -1;
    }
    std::string text() {
        restore();
        return read_file(path);
    }
};

} // namespace

TEST_CASE("audio clock: the frame is the start plus the samples played over 960, and the queue "
          "stays 6 frames") {
    Rig r;
    r.start(100);
    CHECK(r.dev.paused); // until the first tick has queued the start
    r.step();
    CHECK(!r.dev.paused);
    CHECK(r.s.frame == 100);
    CHECK(r.dev.given == expected(r.s, 100, kQueued));
    CHECK(kQueued == 6);

    r.dev.play(kFrame - 1);
    r.step();
    CHECK(r.s.frame == 100);
    r.dev.play(1);
    r.step();
    CHECK(r.s.frame == 101);
    CHECK(r.dev.pending_frames() == static_cast<std::size_t>(kQueued));
    r.dev.play(3 * kFrame + 500);
    r.step();
    CHECK(r.s.frame == 104);
    CHECK(r.dev.taken == 4 * kFrame + 500);
    // Everything queued so far, in order: frames 100..104+5.
    CHECK(r.dev.given == expected(r.s, 100, 4 + kQueued));
    // A loop that stalls longer than the queue: the device runs dry, and the
    // picture waits for the sound instead of running ahead of it.
    r.dev.play(100 * kFrame);
    r.step();
    CHECK(r.s.frame == 104 + kQueued);
    CHECK(r.dev.given == expected(r.s, 100, 4 + 2 * kQueued));
}

TEST_CASE(
    "audio clock: a seek or a step clears the queue and the next samples are the new frame's") {
    Rig r;
    r.start(0);
    r.step();
    r.dev.play(10 * kFrame / 2); // frame 5 half played
    r.step();
    REQUIRE(r.s.frame == 5);
    r.dev.given.clear();
    apply(r.s, Action::forward_second, *r.clock, 0);
    CHECK(r.dev.clears == 1);
    CHECK(r.dev.pending.empty());
    r.step();
    CHECK(r.s.frame == 55);
    CHECK(r.dev.given == expected(r.s, 55, kQueued));
    r.dev.play(2 * kFrame);
    r.step();
    CHECK(r.s.frame == 57);

    r.dev.given.clear();
    apply(r.s, Action::back_second, *r.clock, 0);
    r.step();
    CHECK(r.s.frame == 7);
    CHECK(r.dev.given == expected(r.s, 7, kQueued));

    // A step pauses: the device stops, nothing is queued until Space.
    r.dev.given.clear();
    apply(r.s, Action::step_forward, *r.clock, 0);
    CHECK(r.dev.paused);
    CHECK(r.dev.pending.empty());
    r.step();
    CHECK(r.s.frame == 8);
    CHECK(r.dev.given.empty());
    apply(r.s, Action::toggle_pause, *r.clock, 0);
    r.step();
    CHECK(!r.dev.paused);
    CHECK(r.s.frame == 8);
    CHECK(r.dev.given == expected(r.s, 8, kQueued));
}

TEST_CASE(
    "audio clock: a pause holds the picture and the device; resume goes on at the same sample") {
    Rig r;
    r.start(200);
    r.step();
    r.dev.play(2 * kFrame + 300);
    r.step();
    REQUIRE(r.s.frame == 202);
    const std::vector<std::int16_t> before = r.dev.given;
    apply(r.s, Action::toggle_pause, *r.clock, 0);
    CHECK(r.dev.paused);
    for (int i = 0; i < 10; ++i) {
        r.dev.play(kFrame); // a paused device plays nothing
        r.step();
    }
    CHECK(r.s.frame == 202);
    CHECK(r.dev.taken == 2 * kFrame + 300);
    CHECK(r.dev.given == before); // nothing queued while paused
    apply(r.s, Action::toggle_pause, *r.clock, 0);
    r.step();
    CHECK(!r.dev.paused);
    CHECK(r.s.frame == 202);
    CHECK(r.dev.clears == 0); // the queued sound was kept
    r.dev.play(kFrame - 300);
    r.step();
    CHECK(r.s.frame == 203);
    CHECK(r.dev.given == expected(r.s, 200, 3 + kQueued)); // 200..203+5
}

TEST_CASE(
    "audio clock: L re-makes the synth in the new mode and re-queues from the frame on screen") {
    Rig r;
    const Frame at = 1200; // the flight: cutoff sweeps between keys, where linear and spline differ
    r.start(at);
    r.step();
    r.dev.play(kFrame + 10);
    r.step();
    REQUIRE(r.s.frame == at + 1);
    const std::vector<std::int16_t> spline = expected(r.s, at + 1, kQueued);
    r.dev.given.clear();
    apply(r.s, Action::toggle_interp, *r.clock, 0);
    REQUIRE(r.s.mode == EvalMode::linear);
    r.step();
    CHECK(r.dev.clears == 1);
    CHECK(r.s.frame == at + 1);
    const std::vector<std::int16_t> linear = expected(r.s, at + 1, kQueued);
    REQUIRE(linear != spline); // else this test could not tell the modes apart
    CHECK(r.dev.given == linear);
    r.dev.play(kFrame);
    r.step();
    CHECK(r.s.frame == at + 2);
}

TEST_CASE("audio clock: a reload re-makes the synth from the new tracks at the same frame; a "
          "refused one keeps it") {
    const std::string dir = fresh_dir("player_audio_reload");
    const std::string path = dir + "/music.tracks";
    write_text(path, "track music.volume dims=1 q=14 interp=auto-clamped\n  0 0.8\n");
    Rig r(path);
    r.start(900);
    r.step();
    r.dev.play(3 * kFrame);
    r.step();
    REQUIRE(r.s.frame == 903);
    const std::vector<std::int16_t> loud = expected(r.s, 903, kQueued);
    write_text(path, "track music.volume dims=1 q=14 interp=auto-clamped\n  0 0.25\n");
    r.dev.given.clear();
    apply(r.s, Action::reload, *r.clock, 0);
    r.step();
    CHECK(r.s.frame == 903);
    CHECK(r.dev.clears == 1);
    const std::vector<std::int16_t> quiet = expected(r.s, 903, kQueued);
    REQUIRE(quiet != loud);
    CHECK(r.dev.given == quiet);

    // A refused reload (music.volume is one-dimensional): the sound and the
    // picture keep the last good tracks, and the queue is left alone.
    write_text(path, "track music.volume dims=2 q=14 interp=auto-clamped\n  0 0.25 0.25\n");
    const Demo* good = r.s.loaded.demo.get();
    r.dev.given.clear();
    {
        CaptureStderr err(dir + "/stderr.txt");
        apply(r.s, Action::reload, *r.clock, 0);
        r.step();
    }
    CHECK(r.s.loaded.demo.get() == good);
    CHECK(r.dev.clears == 1);
    CHECK(r.dev.given.empty()); // the queue goes on: 903 + 5 frames were queued, none played since
    bool said = false;
    for (const Message& m : r.s.messages)
        said |= m.error && m.text.find("music.volume") != std::string::npos;
    CHECK(said);
}

TEST_CASE("audio clock: the end of the demo wraps to frame 0, sound and picture alike") {
    Rig r;
    const Frame last = r.s.frame_count - 1;
    r.start(last - 1);
    r.step();
    // Queued: the last two frames, then 0, 1, 2, 3.
    std::vector<std::int16_t> want = expected(r.s, last - 1, 2);
    const std::vector<std::int16_t> head = expected(r.s, 0, kQueued - 2);
    want.insert(want.end(), head.begin(), head.end());
    CHECK(r.dev.given == want);
    r.dev.play(kFrame);
    r.step();
    CHECK(r.s.frame == last);
    r.dev.play(kFrame);
    r.step();
    CHECK(r.s.frame == 0);
    r.dev.play(kFrame);
    r.step();
    CHECK(r.s.frame == 1);
}

TEST_CASE("player clock: no audio device plays the 50 Hz wall clock and says so once") {
    const std::string dir = fresh_dir("player_audio_none");
    PlayerState s = make_player_state(PlayArgs{});
    std::uint64_t ticks = 0;
    CaptureStderr err(dir + "/stderr.txt");
    std::unique_ptr<ClockSource> clock = player_clock(
        s, nullptr, "SDL audio driver 'dummy'", [&ticks] { return ticks; }, 1000, 0);
    CHECK(dynamic_cast<WallClock*>(clock.get()) != nullptr);
    ticks += 1000;
    advance(s, *clock);
    CHECK(s.frame == 50);
    apply(s, Action::forward_second, *clock, 10);
    apply(s, Action::toggle_interp, *clock, 20);
    ticks += 20;
    advance(s, *clock);
    CHECK(s.frame == 101);
    const std::string text =
        "no audio device (SDL audio driver 'dummy'): playing silently at 50 Hz";
    int said = 0;
    for (const Message& m : s.messages)
        said += m.text == text && !m.error;
    CHECK(said == 1);
    CHECK(err.text() == "knot play: " + text + "\n");

    // With a device: its clock, and nothing said.
    PlayerState t = make_player_state(PlayArgs{});
    FakeDevice dev;
    std::unique_ptr<ClockSource> audio = player_clock(
        t, &dev, "", [] { return std::uint64_t{0}; }, 1000, 0);
    CHECK(dynamic_cast<AudioClock*>(audio.get()) != nullptr);
    CHECK(t.messages.empty());
}

TEST_CASE(
    "player: the HUD shows the music's beat and row (125 bpm, 8 rows a beat: a row is 3 frames)") {
    PlayerState s = make_player_state(PlayArgs{});
    // 48000 * 60 / (125 * 8) = 2880 samples a row; frame f starts at 960 f.
    auto line = [](Frame f) {
        const long long row = 960LL * f / 2880;
        return "beat " + std::to_string(row / 8) + " row " + std::to_string(row);
    };
    for (Frame f : {0, 2, 3, 23, 24, 850, 4749}) {
        s.frame = f;
        CHECK(hud_lines(s)[2] == line(f));
    }
    CHECK(line(850) == "beat 35 row 283");
}

TEST_CASE("play: real samples reach SDL's disk audio driver, frame 0's first, in order") {
    const bool has_player =
        run_knot("--version", "version_audio").out.find("with the SDL2 player") !=
        std::string::npos;
    if (!has_player) return; // test_cmd_tracks checks the refusal
    const std::string dir = fresh_dir("play_disk_audio");
    const std::string raw = dir + "/audio.raw";
    const auto r = run_knot_env(
        "env SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=disk SDL_DISKAUDIOFILE='" + raw + "'",
        "play --frames 25", "play_disk_audio");
    CHECK(r.status == 0);
    CHECK(r.err == ""); // a device: nothing to say
    const std::string bytes = read_file(raw);
    std::vector<std::int16_t> got(bytes.size() / 2);
    for (std::size_t i = 0; i < got.size(); ++i) // little-endian S16, as AUDIO_S16SYS is here
        got[i] = static_cast<std::int16_t>(
            static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[2 * i]) |
                                       static_cast<unsigned char>(bytes[2 * i + 1]) << 8));
    // The device writes silence until the first tick unpauses it with six
    // frames queued; those six are then played without a gap.
    const PlayerState s = make_player_state(PlayArgs{});
    std::vector<std::int16_t> want = expected(s, 0, kQueued);
    auto first_sound = [](const std::vector<std::int16_t>& v) {
        std::size_t i = 0;
        while (i < v.size() && v[i] == 0)
            ++i;
        return i;
    };
    const std::size_t g = first_sound(got), w = first_sound(want);
    REQUIRE(w < want.size());
    REQUIRE(got.size() >= g + synth::kFrameValues); // at least a frame of sound was played
    const std::size_t n = std::min(got.size() - g, want.size() - w);
    CHECK(std::vector<std::int16_t>(got.begin() + static_cast<std::ptrdiff_t>(g),
                                    got.begin() + static_cast<std::ptrdiff_t>(g + n)) ==
          std::vector<std::int16_t>(want.begin() + static_cast<std::ptrdiff_t>(w),
                                    want.begin() + static_cast<std::ptrdiff_t>(w + n)));
}

TEST_CASE("player: the HUD adds a module's order when the music has one") {
    // A stand-in for a module: order and row from the frame, as libxmp would say.
    struct Module final : Soundtrack {
        void render_frame(Frame, std::int16_t* out) override {
            std::fill(out, out + synth::kFrameValues, 0);
        }
        MusicPosition position(Frame k) const override {
            return {k / 24, k / 3, static_cast<int>(k / 192)};
        }
        std::string describe() const override { return "a module"; }
    };
    PlayerState s = make_player_state(PlayArgs{});
    s.sound = std::make_unique<Module>();
    s.frame = 1000;
    CHECK(hud_lines(s)[2] == "beat 41 row 333 order 5");
}
