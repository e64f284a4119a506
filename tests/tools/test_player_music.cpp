// The player with --music: the HUD shows a module's order, row, beat and
// tempo (the test's MOD at hand-computed frames), nothing of the kind for a
// WAV, and the synth's beat and row without --music.
#include "tests/tools/music_test_files.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/player_state.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace knot;
using namespace knot::cli;
using namespace knot::test;

namespace {

std::vector<std::string> hud_at(const std::string& music, Frame frame) {
    PlayArgs args;
    args.music = music;
    PlayerState s = make_player_state(args);
    s.frame = frame;
    s.hud = true;
    return hud_lines(s);
}

} // namespace

TEST_CASE("player HUD with --music: a module's order, row, beat and tempo; a WAV has none") {
    const std::string dir = fresh_dir("player_music");
    write_text(dir + "/song.mod", test_mod());
    write_text(dir + "/song.wav", wav16(1, 48000, std::vector<int>(48000, 100)));
    // Frame 401: pattern 1 runs 3 frames a row from frame 384, so row 5; 64 + 6 rows played, beat
    // 69 / 4 = 17.
    const auto module = hud_at(dir + "/song.mod", 401);
    REQUIRE(module.size() > 4);
    CHECK(module[2] == "beat 17 row 5 order 1");
    CHECK(module[3] == "125 bpm speed 3");
    const auto early = hud_at(dir + "/song.mod", 47);
    CHECK(early[2] == "beat 1 row 7 order 0");
    CHECK(early[3] == "125 bpm speed 6");
    const auto wav = hud_at(dir + "/song.wav", 10);
    for (const std::string& l : wav) {
        CHECK(l.rfind("beat ", 0) != 0);
        CHECK(l.find(" bpm speed ") == std::string::npos);
    }
    const auto synth = hud_at("", 0);
    CHECK(synth[2] == "beat 0 row 0");
}
