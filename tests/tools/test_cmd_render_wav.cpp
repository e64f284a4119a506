// `knot render --wav`: the soundtrack of the rendered range as a 16-bit stereo
// WAV (header fields checked against the format's definition), the same
// samples as the synth renders in process, and its errors.
#include "effects/demo_music.hpp"
#include "splines/track_file.hpp"
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <string>

using namespace knot::test;

namespace {
std::uint32_t le32(const std::string& b, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3])) << 24;
}
std::uint32_t le16(const std::string& b, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8;
}
} // namespace

TEST_CASE("render --wav: 960 stereo samples a frame, the synth's own samples, no PNGs") {
    const std::string dir = fresh_dir("render_wav");
    const auto r =
        run_knot("render --wav '" + dir + "/m.wav' --from 700 --to 749 --step 7", "render_wav");
    REQUIRE(r.status == 0);
    CHECK(r.out ==
          "knot render: 50 frames of sound (48000 samples at 48000 Hz) in " + dir + "/m.wav\n");
    const std::string wav = read_file(dir + "/m.wav");
    REQUIRE(wav.size() == 44 + 50 * 960 * 4);
    CHECK(wav.substr(0, 4) == "RIFF");
    CHECK(le32(wav, 4) == wav.size() - 8);
    CHECK(wav.substr(8, 8) == "WAVEfmt ");
    CHECK(le32(wav, 16) == 16);
    CHECK(le16(wav, 20) == 1);      // PCM
    CHECK(le16(wav, 22) == 2);      // channels
    CHECK(le32(wav, 24) == 48000);  // rate
    CHECK(le32(wav, 28) == 192000); // bytes a second
    CHECK(le16(wav, 32) == 4);
    CHECK(le16(wav, 34) == 16);
    CHECK(wav.substr(36, 4) == "data");
    CHECK(le32(wav, 40) == 50 * 960 * 4);
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file();
    CHECK(files == 1); // only the WAV: no frames, no temporary file

    const knot::ParsedTracks parsed =
        knot::parse_track_file(knot::default_tracks_text(), knot::kDefaultTracksName);
    const knot::DemoPtr demo = knot::make_demo(parsed.set);
    knot::synth::Renderer music = knot::make_demo_music(*demo, knot::EvalMode::spline);
    std::vector<std::int16_t> frame(knot::synth::kFrameValues);
    music.render_frame(725, frame.data());
    CHECK(std::memcmp(wav.data() + 44 + 25 * 3840, frame.data(), 3840) == 0);
}

TEST_CASE("render --wav: an unwritable file fails first, with one line, nothing written") {
    const std::string dir = fresh_dir("render_wav_bad");
    for (const auto& [path, err] :
         {std::pair{dir, "knot: cannot write " + dir + ": Is a directory\n"},
          std::pair{dir + "/no/such/m.wav",
                    "knot: cannot write " + dir + "/no/such/m.wav: No such file or directory\n"}}) {
        const auto r = run_knot("render --wav '" + path + "' --from 0 --to 3", "render_wav_bad");
        CHECK(r.status == 1);
        CHECK(r.err == err);
        CHECK(r.out == "");
    }
    CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("render --wav on a terminal: the frames' bar, then the sound's, each to 100 % on a line "
          "of its own") {
    // script(1) (util-linux) runs knot with a terminal for its streams; the
    // terminal ends each line with "\r\n". Without a terminal no bar is drawn
    // (test_cmd_render.cpp). --video makes the sound first, on the same bar.
    const std::string dir = fresh_dir("render_wav_bars");
    const std::string tty = dir + "/tty.txt";
    const std::string knot = std::string("'") + KNOT_BINARY + "' render --wav '" + dir +
                             "/out.wav' --out '" + dir + "/frames' --from 0 --to 9";
    REQUIRE(std::system(
                ("script -qec \"" + knot + "\" /dev/null </dev/null >'" + tty + "'").c_str()) == 0);
    const std::string out = read_file(tty);
    const std::size_t frames = out.find("] 10/10 frames 100%");
    const std::size_t sound = out.find("] 10/10 frames of sound 100%");
    REQUIRE(frames != std::string::npos);
    REQUIRE(sound != std::string::npos);
    CHECK(out.find("\r\n", frames) < out.find("frames of sound")); // the frames' line ended first
    CHECK(out.find("\r[" + std::string(40, ' ') + "]  0/10 frames of sound   0%") ==
          out.find("\r\n", frames) + 2); // the sound's bar starts on the next line, empty
    CHECK(out.find("\r\n", sound) < out.find("knot render:"));
}
