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
