// knot play --rocket without a window: the player state driven by a scripted
// Rocket editor over TCP. The editor checks the GET_TRACK requests for every
// demo track, then its keys must be what the demo renders, its rows where
// the player is, its pause the player's, and SAVE_TRACKS must write the
// playing tracks. The expected picture comes from a demo made from tracks
// built by hand.
#include "effects/demo.hpp"
#include "engine/draw2d.hpp"
#include "engine/framebuffer.hpp"
#include "engine/synth.hpp"
#include "splines/track_file.hpp"
#include "tests/support/rocket_editor.hpp"
#include "tools/player_state.hpp"
#include "tools/rocket_player.hpp"
#include "tools/rocket_socket.hpp"
#include "tools_test_util.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <iterator>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace knot;
using namespace knot::cli;
using knot::test::ScriptedEditor;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct Player {
    PlayerState s;
    ExternalClock clock;
    std::unique_ptr<RocketSession> r;
    long long now = 0;

    Player(const PlayArgs& args, std::uint16_t port) : s(make_player_state(args)) {
        RocketAddress a;
        a.port = port;
        r = std::make_unique<RocketSession>(s, a, make_tcp_transport(a));
    }
    void pump() {
        advance(s, clock);
        rocket_update(s, *r, clock, now);
        now += 20;
    }
    std::function<void()> pumper() {
        return [this] { pump(); };
    }
    template <class F> bool until(F cond) {
        for (int i = 0; i < 300; ++i) {
            if (cond()) return true;
            pump();
            usleep(1000);
        }
        return cond();
    }
    const Track& track(const std::string& name) const {
        return s.loaded.tracks.tracks[static_cast<std::size_t>(s.loaded.tracks.find(name))];
    }
    bool said(const std::string& part, bool error) const {
        for (const Message& m : s.messages)
            if (m.text.find(part) != std::string::npos && m.error == error) return true;
        return false;
    }
};

// Rocket's names for the tracks of a file, worked out here: NAME, or NAME.x,
// NAME.y, NAME.z (the demo has no plain track of more than 3 dimensions;
// its orientation tracks are not Rocket tracks).
std::vector<std::string> expected_names(const TrackSet& set) {
    std::vector<std::string> names;
    for (const Track& t : set.tracks) {
        if (t.orientation) continue; // not a Rocket track
        REQUIRE(t.dims <= 3);
        if (t.dims == 1) names.push_back(t.name);
        for (int d = 0; t.dims > 1 && d < t.dims; ++d)
            names.push_back(t.name + "." + std::string(1, "xyz"[d]));
    }
    return names;
}

std::uint32_t index_of(const std::vector<std::string>& names, const std::string& n) {
    const auto it = std::find(names.begin(), names.end(), n);
    REQUIRE(it != names.end());
    return static_cast<std::uint32_t>(it - names.begin());
}

TrackSet dumped_set() {
    const ParsedTracks p = parse_track_file(knot::test::dumped_tracks(), "dump");
    REQUIRE(p.ok());
    return p.set;
}

void handshake(ScriptedEditor& editor, Player& p, const std::vector<std::string>& names) {
    REQUIRE(editor.accept(p.pumper()));
    const std::string hello = "hello, synctracker!";
    CHECK(editor.read(19, p.pumper()) == Bytes(hello.begin(), hello.end()));
    editor.write("hello, demo!");
    Bytes expected;
    for (const std::string& n : names) {
        const Bytes b = ScriptedEditor::get_track(n);
        expected.insert(expected.end(), b.begin(), b.end());
    }
    CHECK(editor.read(expected.size(), p.pumper()) == expected);
}

// A player of the --tracks file `path`, connected to the editor, which has
// set one key (torus.camera.zoom, row 300): ready for SAVE_TRACKS.
std::unique_ptr<Player> edited_player(ScriptedEditor& editor, const std::string& path) {
    const std::vector<std::string> names = expected_names(dumped_set());
    PlayArgs args;
    args.tracks = path;
    auto p = std::make_unique<Player>(args, editor.port());
    handshake(editor, *p, names);
    editor.write(ScriptedEditor::set_key(index_of(names, "torus.camera.zoom"), 300, 3.0f, 0));
    REQUIRE(p->until([&] { return p->track("torus.camera.zoom").keys.size() == 1; }));
    return p;
}

bool same_pixels(const Framebuffer& a, const Framebuffer& b) {
    return a.color == b.color;
}

} // namespace

TEST_CASE("knot play --rocket: the editor's keys, rows, pause and save drive the player") {
    const std::string dir = knot::test::fresh_dir("rocket_player");
    const std::string path = dir + "/play.tracks";
    knot::test::write_text(path, knot::test::dumped_tracks());
    const TrackSet file = dumped_set();
    const std::vector<std::string> names = expected_names(file);
    REQUIRE(names.size() > 30);

    ScriptedEditor editor;
    PlayArgs args;
    args.tracks = path;
    Player p(args, editor.port());
    handshake(editor, p, names);
    // Playing at frame 0: knot tells the editor its row, 0.
    CHECK(editor.read(5, p.pumper()) == Bytes{3, 0, 0, 0, 0});

    // torus.camera.zoom: one step key on row 300 (frame 900), value 3.
    const Track& before = p.track("torus.camera.zoom");
    const int q = before.q;
    editor.write(ScriptedEditor::set_key(index_of(names, "torus.camera.zoom"), 300, 3.0f, 0));
    REQUIRE(p.until([&] { return p.track("torus.camera.zoom").keys.size() == 1; }));
    CHECK(sample(p.track("torus.camera.zoom"), 1000, EvalMode::spline)[0] == 3 << q);

    // What the demo renders is the demo made from those tracks, built by hand.
    TrackSet expected = file;
    Track& zoom = expected.tracks[static_cast<std::size_t>(expected.find("torus.camera.zoom"))];
    Key k;
    k.frame = 900;
    k.value[0] = 3 << q;
    k.interp = Interp::step;
    zoom.keys = {k};
    build_track(zoom);
    const DemoPtr want = make_demo(expected);
    const DemoPtr old = make_demo(file);
    auto a = std::make_unique<Framebuffer>();
    auto b = std::make_unique<Framebuffer>();
    auto c = std::make_unique<Framebuffer>();
    render_frame(*p.s.loaded.demo, 1000, RenderOptions{}, *a);
    render_frame(*want, 1000, RenderOptions{}, *b);
    render_frame(*old, 1000, RenderOptions{}, *c);
    CHECK(same_pixels(*a, *b));
    CHECK_FALSE(same_pixels(*a, *c)); // the zoom does change the picture

    // A key on a music track re-makes the synth: the player's sound is the
    // sound of the tracks with that key (music.volume 0.25 from row 0 on).
    editor.write(ScriptedEditor::set_key(index_of(names, "music.volume"), 0, 0.25f, 0));
    REQUIRE(p.until([&] { return p.track("music.volume").keys.size() == 1; }));
    TrackSet quiet = file;
    Track& volume = quiet.tracks[static_cast<std::size_t>(quiet.find("music.volume"))];
    Key v;
    v.frame = 0;
    v.value[0] = std::int32_t{1} << (volume.q - 2);
    v.interp = Interp::step;
    volume.keys = {v};
    build_track(volume);
    std::vector<std::int16_t> got(synth::kFrameValues), want_pcm(synth::kFrameValues),
        old_pcm(synth::kFrameValues);
    p.s.sound->render_frame(1000, got.data());
    make_soundtrack(*make_demo(quiet), EvalMode::spline, "")->render_frame(1000, want_pcm.data());
    make_soundtrack(*old, EvalMode::spline, "")->render_frame(1000, old_pcm.data());
    CHECK(got == want_pcm);
    CHECK(got != old_pcm);

    // SET_ROW: the player goes to row 300's frame; PAUSE holds it there.
    editor.write(ScriptedEditor::set_row(300));
    editor.write(ScriptedEditor::pause(true));
    REQUIRE(p.until([&] { return p.s.paused; }));
    CHECK(p.s.frame == 900);
    editor.write(ScriptedEditor::pause(false));
    REQUIRE(p.until([&] { return !p.s.paused; }));
    // Playing on: frame 903 is row 301, which knot tells the editor.
    p.clock.position = 903;
    p.pump();
    CHECK(p.s.frame == 903);
    CHECK(editor.read(5, p.pumper()) == Bytes{3, 0, 0, 1, 0x2D});
    CHECK(p.s.hud_extra == std::vector<std::string>{
                               "rocket: connected",
                               "rocket row 301 (127.0.0.1:" + std::to_string(editor.port()) + ")"});
    const std::vector<std::string> hud = hud_lines(p.s);
    for (const std::string& line : p.s.hud_extra)
        CHECK(std::find(hud.begin(), hud.end(), line) != hud.end());

    // SAVE_TRACKS writes the playing tracks to the --tracks file and says where.
    editor.write(ScriptedEditor::save());
    const std::string where = std::filesystem::absolute(path).lexically_normal().string();
    REQUIRE(p.until([&] {
        return p.said("rocket: saved " + std::to_string(file.tracks.size()) + " tracks to " + where,
                      false);
    }));
    const ParsedTracks saved = parse_track_file(knot::test::read_file(path), path);
    REQUIRE(saved.ok());
    CHECK(same_definition(
        saved.set.tracks[static_cast<std::size_t>(saved.set.find("torus.camera.zoom"))], zoom));
    // Reloading that file keeps the editor's keys on top of it.
    reload(p.s, p.now);
    p.pump();
    CHECK(sample(p.track("torus.camera.zoom"), 1000, EvalMode::spline)[0] == 3 << q);

    // Garbage: one error line, the connection dropped, the tracks kept.
    editor.write(Bytes{7});
    CHECK(editor.closed_by_client(p.pumper()));
    CHECK(p.said("rocket: garbage from the editor (unknown command byte 7); connection dropped",
                 true));
    CHECK_FALSE(p.s.quit);
    CHECK(sample(p.track("torus.camera.zoom"), 1000, EvalMode::spline)[0] == 3 << q);
    CHECK(p.s.hud_extra == std::vector<std::string>{
                               "rocket: lost, reconnecting",
                               "rocket row 301 (127.0.0.1:" + std::to_string(editor.port()) + ")"});
    // The HUD is drawn from x = 2 in 8-pixel glyphs: every Rocket line must fit
    // in the 320-pixel window, as "rocket 127.0.0.1:1338: lost, reconnecting,
    // row 301" did not (RocketEditor's user saw "... lost, reconnectin").
    for (const std::string& line : p.s.hud_extra)
        CHECK(2 + text_width(line) <= kScreenW);
}

TEST_CASE("knot play --rocket without --tracks saves knot.tracks in the working directory") {
    const std::string dir = knot::test::fresh_dir("rocket_player_cwd");
    const std::filesystem::path was = std::filesystem::current_path();
    std::filesystem::current_path(dir);
    ScriptedEditor editor;
    const std::size_t count = dumped_set().tracks.size();
    {
        Player p(PlayArgs{}, editor.port());
        handshake(editor, p, expected_names(dumped_set()));
        editor.write(ScriptedEditor::save());
        REQUIRE(p.until([&] {
            return p.said("rocket: saved " + std::to_string(count) + " tracks to", false);
        }));
    }
    std::filesystem::current_path(was);
    const ParsedTracks saved =
        parse_track_file(knot::test::read_file(dir + "/knot.tracks"), "knot.tracks");
    CHECK(saved.ok());
    CHECK(saved.set.tracks.size() == count);
}

TEST_CASE("knot play --rocket: SAVE_TRACKS into a folder that is gone fails in one line, the "
          "player and the editor's keys go on, and a later save writes them") {
    const std::string dir = knot::test::fresh_dir("rocket_player_gone");
    const std::string path = dir + "/sub/play.tracks";
    std::filesystem::create_directories(dir + "/sub");
    knot::test::write_text(path, knot::test::dumped_tracks());
    ScriptedEditor editor;
    const std::unique_ptr<Player> edited = edited_player(editor, path);
    Player& p = *edited;
    std::filesystem::remove_all(dir + "/sub");
    editor.write(ScriptedEditor::save());
    REQUIRE(p.until([&] { return p.said("rocket: SAVE_TRACKS failed: ", true); }));
    CHECK(p.said("rocket: SAVE_TRACKS failed: cannot write " + path + ": No such file or directory",
                 true));
    CHECK_FALSE(p.s.quit);
    CHECK(p.r->client.phase() == RocketClient::Phase::connected);
    CHECK(std::filesystem::is_empty(dir)); // no temporary left
    // The folder is back: the same keys are saved.
    std::filesystem::create_directories(dir + "/sub");
    editor.write(ScriptedEditor::save());
    REQUIRE(p.until([&] { return p.said("rocket: saved ", false); }));
    const ParsedTracks saved = parse_track_file(knot::test::read_file(path), path);
    REQUIRE(saved.ok());
    CHECK(saved.set.tracks[static_cast<std::size_t>(saved.set.find("torus.camera.zoom"))]
              .keys.size() == 1);
}

TEST_CASE("knot play --rocket: a key past the track's range is clamped, with a note on screen and "
          "stderr") {
    const std::string dir = knot::test::fresh_dir("rocket_player_clamp");
    const std::string path = dir + "/play.tracks";
    knot::test::write_text(path, knot::test::dumped_tracks());
    ScriptedEditor editor;
    const std::unique_ptr<Player> edited = edited_player(editor, path);
    Player& p = *edited;
    const Track& zoom = p.track("torus.camera.zoom");
    REQUIRE(zoom.q == 8); // -128 .. 32767 / 256
    const Frame frame = zoom.keys.at(0).frame;
    const std::vector<std::string> names = expected_names(dumped_set());
    editor.write(ScriptedEditor::set_key(index_of(names, "torus.camera.zoom"), 300, 1e6f, 0));
    REQUIRE(p.until([&] { return p.said("clamped to", false); }));
    CHECK(p.said("rocket: track 'torus.camera.zoom' row 300: value 1000000 in "
                 "'torus.camera.zoom' out of range (-128 .. 127.996), clamped to 127.996",
                 false));
    REQUIRE(p.track("torus.camera.zoom").keys.size() == 1);
    CHECK(p.track("torus.camera.zoom").keys[0].frame == frame);
    CHECK(p.track("torus.camera.zoom").keys[0].value[0] == 32767);
    CHECK(p.r->client.phase() == RocketClient::Phase::connected); // a bad key is no bad editor
}

TEST_CASE(
    "knot play --rocket: SAVE_TRACKS over a read-only --tracks file is refused, root or not") {
    // Root may write any file (the tests run as root here): the file's mode
    // is what protects it, and knot checks it itself.
    const std::string dir = knot::test::fresh_dir("rocket_player_read_only");
    const std::string path = dir + "/play.tracks";
    const std::string text = knot::test::dumped_tracks();
    knot::test::write_text(path, text);
    ::chmod(path.c_str(), 0444);
    ScriptedEditor editor;
    const std::unique_ptr<Player> edited = edited_player(editor, path);
    Player& p = *edited;
    editor.write(ScriptedEditor::save());
    REQUIRE(p.until([&] { return p.said("rocket: SAVE_TRACKS failed: ", true); }));
    CHECK(p.said("rocket: SAVE_TRACKS failed: cannot write " + path +
                     ": the file is read-only (no write permission for anyone)",
                 true));
    CHECK(p.r->client.phase() == RocketClient::Phase::connected);
    CHECK(knot::test::read_file(path) == text);
    CHECK(std::distance(std::filesystem::directory_iterator(dir),
                        std::filesystem::directory_iterator()) == 1); // no temporary
}
