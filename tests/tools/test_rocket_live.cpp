// Live editing against a scripted Rocket editor on a real TCP socket: the
// greeting, GET_TRACK names in order, keys becoming knot tracks, rows, pause,
// save, garbage (each case dropping the connection and keeping the last good
// tracks), loss and reconnection; and the retry timing on a fake transport.
#include "splines/track_file.hpp"
#include "tests/support/files.hpp"
#include "tests/support/rocket_editor.hpp"
#include "tools/rocket_client.hpp"
#include "tools/rocket_live.hpp"
#include "tools/rocket_socket.hpp"

#include <doctest/doctest.h>

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace knot;
using namespace knot::cli;
using knot::test::ScriptedEditor;
using Bytes = std::vector<std::uint8_t>;

namespace {

const char* const kTracks = "track zoom q=8 interp=linear\n"
                            "  0   2\n"
                            "  30  4\n"
                            "track pos dims=3 q=4 rocket=catmull-rom\n"
                            "  0   0 0 0\n"
                            "  60  1 2 3\n";

TrackSet file_tracks() {
    const ParsedTracks p = parse_track_file(kTracks, "live.tracks");
    REQUIRE(p.ok());
    return p.set;
}

Bytes text(const std::string& s) {
    return {s.begin(), s.end()};
}

bool contains(const std::vector<std::string>& lines, const std::string& part) {
    for (const std::string& l : lines)
        if (l.find(part) != std::string::npos) return true;
    return false;
}

// knot's side as the player drives it: the client and the live tracks,
// advanced 20 ms of (fake) time per pump.
struct Knot {
    TrackSet file = file_tracks();
    TrackSet playing = file;
    RocketLive live{file, Timeline{}};
    RocketAddress address;
    std::unique_ptr<RocketTransport> transport;
    std::unique_ptr<RocketClient> client;
    long long now = 0;
    std::vector<std::string> messages;
    std::vector<std::uint32_t> seeks;
    std::vector<bool> pauses;
    int saves = 0;
    bool refused = false;

    explicit Knot(std::uint16_t port, const std::vector<std::string>& hosts = {}) {
        address.port = port;
        transport = hosts.empty() ? make_tcp_transport(address) : make_tcp_transport(hosts, port);
        client = std::make_unique<RocketClient>(*transport, address, live.names());
    }
    void pump() {
        const RocketEvents ev = client->update(now);
        now += 20;
        messages.insert(messages.end(), ev.messages.begin(), ev.messages.end());
        if (ev.seek_row) seeks.push_back(*ev.seek_row);
        if (ev.paused) pauses.push_back(*ev.paused);
        saves += ev.save ? 1 : 0;
        const RocketApplied a = live.apply(client->tracks(), ev.changed, playing);
        messages.insert(messages.end(), a.messages.begin(), a.messages.end());
        refused = refused || a.error;
    }
    std::function<void()> pumper() {
        return [this] { pump(); };
    }
    void pump_for(int n) {
        for (int i = 0; i < n; ++i)
            pump();
    }
    const Track& zoom() const { return playing.tracks[0]; }
    const Track& pos() const { return playing.tracks[1]; }
};

// The handshake as the editor sees it: the greeting, then one GET_TRACK per
// Rocket track in knot's order.
void handshake(ScriptedEditor& editor, Knot& k) {
    REQUIRE(editor.accept(k.pumper()));
    CHECK(editor.read(19, k.pumper()) == text("hello, synctracker!"));
    editor.write("hello, demo!");
    Bytes expected;
    for (const char* n : {"zoom", "pos.x", "pos.y", "pos.z"}) {
        const Bytes b = ScriptedEditor::get_track(n);
        expected.insert(expected.end(), b.begin(), b.end());
    }
    CHECK(editor.read(expected.size(), k.pumper()) == expected);
    CHECK(k.client->phase() == RocketClient::Phase::connected);
}

// Polls a transport until it is connected (bounded).
bool pump_until_open(RocketTransport& t) {
    std::string why;
    for (int i = 0; i < 300; ++i) {
        if (t.poll(why) == RocketTransport::State::open) return true;
        usleep(1000);
    }
    return false;
}

// A transport connected to the editor, which has accepted it.
std::unique_ptr<RocketTransport> connected_transport(ScriptedEditor& editor) {
    RocketAddress a;
    a.port = editor.port();
    std::unique_ptr<RocketTransport> t = make_tcp_transport(a);
    std::string why;
    REQUIRE(t->open(why));
    REQUIRE(editor.accept([&] { t->poll(why); }));
    REQUIRE(pump_until_open(*t));
    return t;
}

// Pumps until cond holds (bounded).
template <class F> bool pump_until(Knot& k, F cond) {
    for (int i = 0; i < 300; ++i) {
        if (cond()) return true;
        k.pump();
        usleep(1000);
    }
    return cond();
}

} // namespace

TEST_CASE("scripted editor: greeting, tracks, keys, rows, pause and save") {
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    CHECK(k.client->status() ==
          "rocket 127.0.0.1:" + std::to_string(editor.port()) + ": connected");
    // Connecting changed nothing: the editor has sent no keys yet.
    CHECK(same_definition(k.zoom(), k.file.tracks[0]));

    // zoom: row 10 (frame 30) = 3.0, Rocket linear (the track's rocket=,
    // auto-clamped by default); one key holds everywhere: raw 3 * 256.
    editor.write(ScriptedEditor::set_key(0, 10, 3.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
    CHECK(k.zoom().keys[0].frame == 30);
    CHECK(k.zoom().keys[0].interp == Interp::auto_clamped);
    CHECK(sample(k.zoom(), 0, EvalMode::spline)[0] == 768);
    CHECK(sample(k.zoom(), 99, EvalMode::spline)[0] == 768);

    // A second zoom key, smooth from row 0: value 1 at frame 0 to 3 at frame 30;
    // smoothstep at frame 15 is exactly half way: 2.0 = raw 512.
    editor.write(ScriptedEditor::set_key(0, 0, 1.0f, 2));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 2; }));
    CHECK(sample(k.zoom(), 0, EvalMode::spline)[0] == 256);
    CHECK(sample(k.zoom(), 15, EvalMode::spline)[0] == 512);
    CHECK(sample(k.zoom(), 30, EvalMode::spline)[0] == 768);
    CHECK(same_definition(k.pos(), k.file.tracks[1])); // untouched

    // pos.x only: y and z keep the file's values at that frame (frame 30: the
    // file's line from 0 to (1, 2, 3) over 60 frames is half way: 1 and 1.5).
    editor.write(ScriptedEditor::set_key(1, 10, -1.5f, 0));
    REQUIRE(pump_until(k, [&] { return k.pos().keys.size() == 1; }));
    CHECK(sample(k.pos(), 30, EvalMode::spline) == TrackValue{-24, 16, 24, 0, 0, 0, 0, 0});

    // DELETE_KEY: back to one zoom key.
    editor.write(ScriptedEditor::delete_key(0, 0));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));

    // SET_ROW and PAUSE from the editor arrive as events.
    editor.write(ScriptedEditor::set_row(20));
    editor.write(ScriptedEditor::pause(true));
    REQUIRE(pump_until(k, [&] { return !k.pauses.empty(); }));
    CHECK(k.seeks == std::vector<std::uint32_t>{20});
    CHECK(k.pauses == std::vector<bool>{true});

    // knot playing tells the editor its row, once per change: 3, row 21.
    RocketEvents ev;
    k.client->playing_row(21, k.now, ev);
    k.client->playing_row(21, k.now, ev);
    CHECK(editor.read(5, k.pumper()) == Bytes{3, 0, 0, 0, 21});
    editor.write(ScriptedEditor::save());
    REQUIRE(pump_until(k, [&] { return k.saves == 1; }));
    const std::string dir = knot::test::output_dir() + "/rocket_live";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/saved.tracks";
    const std::string note = save_rocket_tracks(k.playing, path);
    CHECK(note == "rocket: saved 2 tracks to " +
                      std::filesystem::absolute(path).lexically_normal().string());
    const ParsedTracks saved = parse_track_file(knot::test::read_file(path), path);
    REQUIRE(saved.ok());
    REQUIRE(saved.set.tracks.size() == 2);
    CHECK(same_definition(saved.set.tracks[0], k.zoom()));
    CHECK(same_definition(saved.set.tracks[1], k.pos()));
    CHECK(saved.set.tracks[0].keys[0].frame == 30);
}

TEST_CASE("scripted editor: RocketEditor's own bytes (emoon/rocket 68a18d8, as captured)") {
    // The real editor answers the greeting and, in the same packet, pauses
    // the demo and sends its cursor row (PAUSE 1, SET_ROW 10); it sends the
    // keys it has once a track is asked for, and a cursor move sometimes as
    // two packets (the command byte, then the row).
    ScriptedEditor editor;
    Knot k(editor.port());
    REQUIRE(editor.accept(k.pumper()));
    CHECK(editor.read(19, k.pumper()) == text("hello, synctracker!"));
    Bytes hello = text("hello, demo!");
    hello.insert(hello.end(), {0x04, 0x01, 0x03, 0x00, 0x00, 0x00, 0x0a});
    editor.write(hello);
    Bytes expected;
    for (const char* n : {"zoom", "pos.x", "pos.y", "pos.z"}) {
        const Bytes b = ScriptedEditor::get_track(n);
        expected.insert(expected.end(), b.begin(), b.end());
    }
    CHECK(editor.read(expected.size(), k.pumper()) == expected);
    // Track 0 = 0.25 on row 10, type step, as it sent fade: 00 00000000 0000000a
    // 3e800000 00.
    editor.write(
        Bytes{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x0a, 0x3e, 0x80, 0x00, 0x00, 0x00});
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
    editor.write(Bytes{0x03});
    k.pump_for(3);
    editor.write(Bytes{0x00, 0x00, 0x00, 0x0e});
    REQUIRE(pump_until(k, [&] { return k.seeks.size() == 2; }));
    CHECK(k.seeks == std::vector<std::uint32_t>{10, 14});
    CHECK(k.pauses == std::vector<bool>{true});
    CHECK(k.zoom().keys[0].frame == 30);
    CHECK(k.zoom().keys[0].interp == Interp::step);
    CHECK(sample(k.zoom(), 0, EvalMode::spline)[0] == 64); // 0.25 in q=8
    CHECK(k.client->phase() == RocketClient::Phase::connected);
}

TEST_CASE("scripted editor: a key that overshoots int16 is refused, the last good track stays") {
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    // pos is catmull-rom in Rocket's linear keys, q=4: -2048 .. 2047.9375.
    // Two keys 0 -> 2000: a straight cubic (both end tangents the chord).
    editor.write(ScriptedEditor::set_key(1, 0, 0.0f, 1));
    editor.write(ScriptedEditor::set_key(1, 10, 2000.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.pos().keys.size() == 2 && k.pos().keys[1].frame == 30; }));
    const Track good = k.pos();
    // A third key holding 2000: the middle key's tangent (1000 a segment)
    // carries the second segment above 2000 + 128 > 2047.9375.
    editor.write(ScriptedEditor::set_key(1, 20, 2000.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.refused; }));
    CHECK(same_definition(k.pos(), good));
    CHECK(contains(k.messages, "rocket: track 'pos' key at row 10 (frame 30): segment to the "
                               "next key overshoots the 16-bit range in dimension 1"));
    CHECK(contains(k.messages, "; keeping the last good track"));
    // Still connected, still following the editor.
    editor.write(ScriptedEditor::set_key(1, 20, 0.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.pos().keys.size() == 3; }));
    CHECK(sample(k.pos(), 60, EvalMode::spline)[0] == 0);
}

TEST_CASE("scripted editor: an out-of-range value is reported once, not on every later edit") {
    // RocketEditor sends each edit as one SET_KEY; a track is rebuilt from all
    // of its keys each time, and the clamp of row 5 must not be told again
    // when row 4 (or the same row 5 again) is edited.
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    const auto told = [&] {
        int n = 0;
        for (const std::string& m : k.messages)
            n += m.find("row 5: value 1000 in 'zoom' out of range") != std::string::npos;
        return n;
    };
    editor.write(ScriptedEditor::set_key(0, 5, 1000.0f, 0));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
    CHECK(told() == 1);
    CHECK(contains(k.messages, "rocket: track 'zoom' row 5: value 1000 in 'zoom' out of range "
                               "(-128 .. 127.996), clamped to 127.996"));
    editor.write(ScriptedEditor::set_key(0, 4, 0.5f, 0));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 2; }));
    editor.write(ScriptedEditor::set_key(0, 5, 1000.0f, 0));
    editor.write(ScriptedEditor::set_key(0, 6, 2.0f, 0));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 3; }));
    CHECK(told() == 1);
    CHECK(sample(k.zoom(), 15, EvalMode::spline)[0] == 32767); // still clamped: 127.996 * 256
    // Fixed in the editor, then out of range again: that is news, told again.
    editor.write(ScriptedEditor::set_key(0, 5, 1.0f, 0));
    REQUIRE(pump_until(k, [&] { return sample(k.zoom(), 15, EvalMode::spline)[0] == 256; }));
    editor.write(ScriptedEditor::set_key(0, 5, 1000.0f, 0));
    REQUIRE(pump_until(k, [&] { return told() == 2; }));
    // Another row clamped the same way is counted into that note ("and 1
    // more like it"), not told as news.
    editor.write(ScriptedEditor::set_key(0, 8, 1000.0f, 0));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 4; }));
    k.pump_for(5);
    CHECK(told() == 2);
}

TEST_CASE("scripted editor: garbage drops the connection, knot keeps its tracks") {
    struct Case {
        const char* what;
        Bytes bytes;
        const char* message;
    };
    const std::vector<Case> cases = {
        {"unknown command", {9}, "garbage from the editor (unknown command byte 9)"},
        {"GET_TRACK from the editor", ScriptedEditor::get_track("zoom"),
         "garbage from the editor (unknown command byte 2)"},
        {"type above 3", ScriptedEditor::set_key(0, 5, 1.0f, 4),
         "garbage from the editor (key type 4 at row 5 (types are 0 .. 3))"},
        {"track not asked for", ScriptedEditor::set_key(4, 5, 1.0f, 0),
         "garbage from the editor (key for track index 4, but only 4 tracks were asked for)"},
        {"delete on a track not asked for", ScriptedEditor::delete_key(100, 0),
         "garbage from the editor (key for track index 100"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.what);
        ScriptedEditor editor;
        Knot k(editor.port());
        handshake(editor, k);
        editor.write(ScriptedEditor::set_key(0, 10, 3.0f, 1));
        REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
        const Track good = k.zoom();
        // A whole good key and the garbage in one packet: the key is applied,
        // the garbage drops the connection.
        Bytes b = ScriptedEditor::set_key(0, 20, 5.0f, 0);
        b.insert(b.end(), c.bytes.begin(), c.bytes.end());
        editor.write(b);
        CHECK(editor.closed_by_client(k.pumper()));
        CHECK(contains(k.messages, std::string("rocket: ") + c.message));
        CHECK(contains(k.messages, "connection dropped"));
        CHECK(k.zoom().keys.size() == 2);
        CHECK(k.zoom().keys[0].frame == good.keys[0].frame);
        CHECK(same_definition(k.pos(), k.file.tracks[1]));
        CHECK(k.client->phase() == RocketClient::Phase::waiting);
        // It retries a second later and takes the editor's keys again.
        handshake(editor, k);
    }
}

TEST_CASE("scripted editor: half a command is never applied") {
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    const Bytes key = ScriptedEditor::set_key(0, 10, 3.0f, 1);
    editor.write(Bytes(key.begin(), key.begin() + 9));
    k.pump_for(20);
    CHECK(same_definition(k.zoom(), k.file.tracks[0]));
    editor.drop(); // the editor quits mid-command
    REQUIRE(pump_until(k, [&] { return k.client->phase() == RocketClient::Phase::waiting; }));
    CHECK(same_definition(k.zoom(), k.file.tracks[0]));
    CHECK(contains(k.messages, "lost"));
}

TEST_CASE("an editor past a track's key limit: the further keys ignored, said once") {
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    Bytes keys;
    for (std::uint32_t row = 0; row <= kMaxKeysPerTrack + 10; ++row) {
        const Bytes key = ScriptedEditor::set_key(0, row, 1.0f, 0);
        keys.insert(keys.end(), key.begin(), key.end());
    }
    std::thread writer([&] {
        try {
            editor.write(keys);
        } catch (const std::runtime_error&) { // the check below fails
        }
    });
    // Bounded in time, not in pumps: on a loaded machine the writer may not
    // have sent a byte for many of them.
    const auto said = [&] {
        for (const std::string& m : k.messages)
            if (m.find("the most a track takes") != std::string::npos) return true;
        return false;
    };
    for (int i = 0; i < 20000 && !said(); ++i) {
        k.pump();
        usleep(1000);
    }
    k.pump_for(5);
    writer.join();
    CHECK(k.client->tracks()[0].keys.size() == kMaxKeysPerTrack);
    int told = 0;
    for (const std::string& m : k.messages)
        told += m == "rocket: the editor sent 65536 keys for track 'zoom', the most a track "
                     "takes: further keys are ignored";
    CHECK(told == 1);
    CHECK(k.client->phase() == RocketClient::Phase::connected);
}

TEST_CASE("an editor sending without pause: a frame reads a frame's worth, the rest waits") {
    // Before, receive() read until the socket was empty: an editor writing
    // as fast as knot read held the frame up and grew knot's memory.
    ScriptedEditor editor;
    const std::unique_ptr<RocketTransport> t = connected_transport(editor);
    std::string why;
    const std::size_t total = 1 << 20; // SAVE_TRACKS bytes: far more than the socket holds
    std::atomic<std::size_t> sent{0};
    std::thread flood([&] {
        try {
            for (std::size_t at = 0; at < total; at += 4096) {
                editor.write(Bytes(4096, 5));
                sent.fetch_add(4096);
            }
        } catch (const std::runtime_error&) { // dropped below, after a failed check
        }
    });
    // Until the socket's buffers are full (hundreds of KiB; the writer then
    // waits): more than a frame's worth sent, then no progress for three
    // windows in a row, within 10 s. (A fixed sleep, and then one still
    // window, were too short on a loaded machine.)
    int still = 0;
    for (int i = 0; i < 200 && still < 3; ++i) {
        const std::size_t before = sent.load();
        usleep(50 * 1000);
        still = before >= kRocketReceiveMax && sent.load() == before ? still + 1 : 0;
    }
    Bytes got;
    CHECK(t->receive(got, why));
    CHECK(got.size() == kRocketReceiveMax);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (got.size() < total && std::chrono::steady_clock::now() < deadline) {
        const std::size_t before = got.size();
        REQUIRE(t->receive(got, why));
        CHECK(got.size() - before <= kRocketReceiveMax);
        usleep(500);
    }
    CHECK(got.size() == total);
    if (got.size() < total) editor.drop(); // lets the writer fail rather than block
    flood.join();
    CHECK(got == Bytes(total, 5));
}

TEST_CASE("an editor that never reads: past kRocketUnsentMax unsent the send fails, knot's "
          "memory stays flat") {
    // Before, every send queued its bytes and succeeded: knot's queue grew by
    // 5 bytes a row change for as long as it played.
    ScriptedEditor editor;
    const std::unique_ptr<RocketTransport> t = connected_transport(editor);
    std::string why;
    const Bytes chunk(64 * 1024, 3);
    std::size_t sent = 0;
    bool failed = false;
    // 64 MiB: far more than the socket's buffers and the limit hold together.
    while (!failed && sent < (std::size_t{64} << 20)) {
        failed = !t->send(chunk, why);
        sent += chunk.size();
    }
    CHECK(failed);
    CHECK(why == kRocketNotReading);
    CHECK(sent > kRocketUnsentMax);
}

TEST_CASE("scripted editor: an editor that never reads is dropped with one line, knot "
          "reconnects") {
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    // knot plays on, sending its row as it changes; the editor reads nothing.
    // Bounded at 64 MiB of rows, far more than the socket's buffers (4 MiB
    // here) and the limit hold together.
    RocketEvents ev;
    std::uint32_t row = 0;
    while (k.client->phase() == RocketClient::Phase::connected && row < (64u << 20) / 5)
        k.client->playing_row(++row, k.now, ev);
    CHECK(k.client->phase() == RocketClient::Phase::waiting);
    CHECK(row > kRocketUnsentMax / 5); // the limit, not an error, ended it
    REQUIRE(ev.messages.size() == 1);
    CHECK(ev.messages[0] == "rocket: connection to 127.0.0.1:" + std::to_string(editor.port()) +
                                " lost (" + kRocketNotReading +
                                "); keeping the last keys, retrying every second");
    // The editor is back (reading): the same handshake as after any loss.
    handshake(editor, k);
}

TEST_CASE("scripted editor: a wrong greeting is not a Rocket editor") {
    ScriptedEditor editor;
    Knot k(editor.port());
    REQUIRE(editor.accept(k.pumper()));
    CHECK(editor.read(19, k.pumper()) == text("hello, synctracker!"));
    editor.write("HTTP/1.1 400");
    CHECK(editor.closed_by_client(k.pumper()));
    CHECK(contains(k.messages, "is not a Rocket editor (its greeting is not 'hello, demo!')"));
}

TEST_CASE("scripted editor: a lost connection keeps the keys and reconnects") {
    ScriptedEditor editor;
    Knot k(editor.port());
    handshake(editor, k);
    editor.write(ScriptedEditor::set_key(0, 10, 3.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
    editor.drop();
    REQUIRE(pump_until(k, [&] { return k.client->phase() == RocketClient::Phase::waiting; }));
    CHECK(contains(k.messages, "connection to 127.0.0.1:" + std::to_string(editor.port()) +
                                   " lost (the editor closed the connection); keeping the last "
                                   "keys, retrying every second"));
    CHECK(k.client->status().find("lost, reconnecting") != std::string::npos);
    CHECK(k.zoom().keys.size() == 1); // the last keys play on
    CHECK(sample(k.zoom(), 0, EvalMode::spline)[0] == 768);
    // The editor is back: the same handshake, then its keys.
    handshake(editor, k);
    editor.write(ScriptedEditor::set_key(0, 4, 1.0f, 0));
    REQUIRE(
        pump_until(k, [&] { return k.zoom().keys.size() == 1 && k.zoom().keys[0].frame == 12; }));
}

TEST_CASE("a host with an IPv6 address first: knot goes on to its IPv4 address") {
    // RocketEditor listens on IPv4 only, and "localhost" resolves to ::1
    // before 127.0.0.1 on many systems (Debian's /etc/hosts): knot used to
    // try ::1 alone, refused every second, and never reached the editor.
    ScriptedEditor editor; // 127.0.0.1 only, as RocketEditor
    Knot k(editor.port(), {"::1", "127.0.0.1"});
    handshake(editor, k);
    editor.write(ScriptedEditor::set_key(0, 10, 3.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
    CHECK(sample(k.zoom(), 0, EvalMode::spline)[0] == 768);
    CHECK_FALSE(contains(k.messages, "no editor at"));
}

namespace {

// A listener on 127.0.0.2 that answers nobody: its backlog of one is filled
// at once, so later connections hang unanswered (their SYNs are dropped), as
// behind a firewall that drops rather than refuses.
struct SilentAddress {
    int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    int filler = ::socket(AF_INET, SOCK_STREAM, 0);
    explicit SilentAddress(std::uint16_t port) {
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(0x7f000002);
        a.sin_port = htons(port);
        REQUIRE(::bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
        REQUIRE(::listen(listener, 0) == 0);
        REQUIRE(::connect(filler, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
        // The queue is full now: a further connection stays unanswered.
        const int probe = ::socket(AF_INET, SOCK_STREAM, 0);
        ::fcntl(probe, F_SETFL, O_NONBLOCK);
        CHECK(::connect(probe, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0);
        pollfd p{probe, POLLOUT, 0};
        CHECK(::poll(&p, 1, 200) == 0);
        ::close(probe);
    }
    ~SilentAddress() {
        ::close(filler);
        ::close(listener);
    }
    SilentAddress(const SilentAddress&) = delete;
    SilentAddress& operator=(const SilentAddress&) = delete;
};

} // namespace

TEST_CASE("an address that never answers: after a second knot goes on to the next one") {
    ScriptedEditor editor; // on 127.0.0.1
    SilentAddress silent(editor.port());
    // Before, each attempt waited a second on the first address, gave up and
    // started again from it: the editor on the second was never reached.
    Knot k(editor.port(), {"127.0.0.2", "127.0.0.1"});
    handshake(editor, k);
    editor.write(ScriptedEditor::set_key(0, 10, 3.0f, 1));
    REQUIRE(pump_until(k, [&] { return k.zoom().keys.size() == 1; }));
    CHECK(sample(k.zoom(), 0, EvalMode::spline)[0] == 768);
}

TEST_CASE("no editor yet: knot says so once and plays the file's tracks") {
    std::uint16_t port = 0;
    {
        ScriptedEditor gone; // a port nobody listens on once it is closed
        port = gone.port();
    }
    Knot k(port);
    k.pump_for(120); // 2.4 s of fake time: three attempts
    CHECK(k.client->phase() != RocketClient::Phase::connected);
    int told = 0;
    for (const std::string& m : k.messages)
        told += m.find("no editor at") != std::string::npos;
    CHECK(told == 1);
    CHECK(k.client->status() ==
          "rocket 127.0.0.1:" + std::to_string(port) + ": waiting for the editor");
    CHECK(same_definition(k.zoom(), k.file.tracks[0]));
}

namespace {

// A transport whose connection always fails, counting the attempts.
struct Refusing final : RocketTransport {
    std::vector<long long>* attempts;
    long long* now;
    bool open(std::string& why) override {
        attempts->push_back(*now);
        why = "refused";
        return false;
    }
    State poll(std::string&) override { return State::closed; }
    bool receive(std::vector<std::uint8_t>&, std::string&) override { return false; }
    bool send(std::span<const std::uint8_t>, std::string&) override { return false; }
    void close() override {}
};

} // namespace

TEST_CASE("retry timing: one attempt a second") {
    std::vector<long long> attempts;
    long long now = 0;
    Refusing t;
    t.attempts = &attempts;
    t.now = &now;
    RocketClient c(t, RocketAddress{}, {"a"});
    for (now = 0; now <= 3000; now += 100)
        c.update(now);
    CHECK(attempts == std::vector<long long>{0, 1000, 2000, 3000});
}

namespace {

// A transport that connects (or not) and then stays silent; `addresses` is
// how many addresses the host resolved to, each tried in turn.
struct Silent final : RocketTransport {
    bool answers = false; // false: every connection stays connecting
    int addresses = 1, tried = 0, sends = 0;
    bool open(std::string&) override {
        tried = 1;
        return true;
    }
    State poll(std::string&) override { return answers ? State::open : State::connecting; }
    bool try_next(std::string&) override {
        if (tried >= addresses) return false;
        ++tried;
        return true;
    }
    bool receive(std::vector<std::uint8_t>&, std::string&) override { return true; }
    bool send(std::span<const std::uint8_t>, std::string&) override {
        ++sends;
        return true;
    }
    void close() override {}
};

// The messages of updates at now = 0, 100, ... up to `until` ms.
std::vector<std::pair<long long, std::string>> run_until(RocketClient& c, long long until) {
    std::vector<std::pair<long long, std::string>> said;
    for (long long now = 0; now <= until; now += 100)
        for (const std::string& m : c.update(now).messages)
            said.push_back({now, m});
    return said;
}

} // namespace

TEST_CASE("an address that never answers is left after a second; an editor that never greets is "
          "dropped after five") {
    RocketAddress a;
    a.port = 4242;
    {
        // Two addresses, neither answering: the second is tried after a
        // second, the connection dropped after two, then retried.
        Silent t;
        t.addresses = 2;
        RocketClient c(t, a, {"zoom"});
        const auto said = run_until(c, 2100);
        REQUIRE(!said.empty());
        CHECK(said[0].first == 2000);
        CHECK(said[0].second ==
              "rocket: no editor at 127.0.0.1:4242 (no answer within a second); playing the "
              "file's tracks, retrying every second");
        CHECK(c.phase() != RocketClient::Phase::connected);
    }
    {
        // Connected, greeted by knot, then nothing: dropped at 5 s as an error.
        Silent t;
        t.answers = true;
        RocketClient c(t, a, {"zoom"});
        const auto said = run_until(c, 5100);
        CHECK(t.sends >= 1); // knot's greeting went out
        REQUIRE(said.size() == 1);
        CHECK(said[0].first == 5000);
        CHECK(said[0].second ==
              "rocket: the editor at 127.0.0.1:4242 did not greet within 5 seconds; dropped; "
              "keeping the last keys, retrying every second");
        CHECK(c.phase() != RocketClient::Phase::greeting);
    }
}

TEST_CASE("[HOST:]PORT") {
    RocketAddress a;
    std::string why;
    REQUIRE(parse_rocket_address("1338", a, why));
    CHECK(a.text() == "127.0.0.1:1338");
    REQUIRE(parse_rocket_address("editor.local:9000", a, why));
    CHECK(a.host == "editor.local");
    CHECK(a.port == 9000);
    CHECK_FALSE(parse_rocket_address("70000", a, why));
    CHECK(why == "port '70000' is not 1 .. 65535 (expected [HOST:]PORT, e.g. 1338)");
    CHECK_FALSE(parse_rocket_address(":12", a, why));
    CHECK_FALSE(parse_rocket_address("host:", a, why));
    CHECK_FALSE(parse_rocket_address("12x", a, why));
}

TEST_CASE("[HOST:]PORT as a hostile user writes it: one line each, the address kept unchanged") {
    RocketAddress a;
    a.host = "kept";
    std::string why;
    const std::string usage = " (expected [HOST:]PORT)";
    const std::string port = " is not 1 .. 65535 (expected [HOST:]PORT, e.g. 1338)";
    const std::string host = "' is not a host name or address (letters, digits, '-', '.', at most "
                             "253 characters; IPv6 as [::1]:1338)";
    const std::string long_host(300, 'a');
    const std::pair<std::string, std::string> bad[] = {
        {"", "port ''" + port},
        {":", "':' has no host before ':'" + usage},
        {"host:0", "port '0'" + port},
        {"host:99999", "port '99999'" + port},
        {"host:-1", "port '-1'" + port},
        {"host:+1", "port '+1'" + port},
        {"host:4294967297", "port '4294967297'" + port},
        {long_host + ":1338", "host '" + std::string(40, 'a') + "..." + host},
        {"a\nb:1338", "the address has a space or a control character" + usage},
        {"a b:1338", "the address has a space or a control character" + usage},
        {"a/b:1338", "host 'a/b" + host},
        {"[::1]", "'[::1]' has no ]:PORT after an address in brackets (e.g. [::1]:1338)"},
        {"[::1:1338", "'[::1:1338' has no ]:PORT after an address in brackets (e.g. [::1]:1338)"},
        {"[]:1338", "'[]:1338' has no host before ':'" + usage},
        {"[::1]:", "port ''" + port},
        // IPv6 without brackets: where would its port start?
        {"::1", "'::1' is not HOST:PORT (an IPv6 address goes in brackets: [::1]:1338)"},
        {"::1:9000", "'::1:9000' is not HOST:PORT (an IPv6 address goes in brackets: [::1]:1338)"},
        {"127.0.0.1:1338:5",
         "'127.0.0.1:1338:5' is not HOST:PORT (an IPv6 address goes in brackets: [::1]:1338)"},
        {"%:1", "'%:1' is not HOST:PORT (an IPv6 address goes in brackets: [::1]:1338)"},
        {"[localhost]:1338", "'[localhost]:1338': brackets are for IPv6 addresses ([::1]:1338); "
                             "a name or IPv4 address goes without them (localhost:1338)"},
        {std::string(300, '7'), "port '" + std::string(40, '7') + "...'" + port},
    };
    for (const auto& c : bad) {
        const std::string& text = c.first; // not a structured binding: clang 14 cannot CAPTURE one
        CAPTURE(text);
        CHECK_FALSE(parse_rocket_address(text, a, why));
        CHECK(why == c.second);
        CHECK(a.host == "kept");
    }
    REQUIRE(parse_rocket_address("[::1]:1338", a, why));
    CHECK(a.host == "::1");
    CHECK(a.port == 1338);
    CHECK(a.text() == "[::1]:1338");
    REQUIRE(parse_rocket_address("[fe80::1%lo]:9000", a, why)); // a zone, in brackets
    CHECK(a.host == "fe80::1%lo");
    CHECK(a.port == 9000);
    REQUIRE(parse_rocket_address(std::string(253, 'b') + ":1", a, why));
    CHECK(a.host.size() == 253);
    REQUIRE(parse_rocket_address("my-editor.local:65535", a, why));
    CHECK(a.text() == "my-editor.local:65535");
}
