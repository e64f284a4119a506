// `--music FILE` through the real knot binary: a WAV and a MOD the test
// writes itself become the soundtrack `render --wav` writes, the Ogg in
// tests/tools/data decodes to its tone, and every kind of bad file is one
// line naming it, exit 1, with nothing written (render) and no window (play).
#include "tests/support/files.hpp"
#include "tests/tools/music_test_files.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace knot::test;

namespace {

std::string q(const std::string& path) {
    return "'" + path + "'";
}

// The 16-bit samples of a WAV knot wrote (its data chunk starts at byte 44).
std::vector<int> wav_samples(const std::string& wav) {
    std::vector<int> out;
    for (std::size_t i = 44; i + 1 < wav.size(); i += 2)
        out.push_back(static_cast<std::int16_t>(static_cast<std::uint16_t>(
            static_cast<unsigned char>(wav[i]) | static_cast<unsigned char>(wav[i + 1]) << 8)));
    return out;
}

} // namespace

TEST_CASE("render --music FILE.wav --wav: the file's samples, frame for frame, then silence") {
    const std::string dir = fresh_dir("music_render_wav");
    std::vector<int> samples;
    for (int n = 0; n < 2 * 1500; ++n)
        samples.push_back((n * 4001) % 50001 - 25000);
    write_text(dir + "/in.wav", wav16(2, 48000, samples));
    const auto r = run_knot("render --music " + q(dir + "/in.wav") + " --wav " +
                                q(dir + "/out.wav") + " --from 1 --to 2",
                            "music_render_wav");
    REQUIRE(r.status == 0);
    CHECK(r.err == "");
    const std::vector<int> out = wav_samples(read_file(dir + "/out.wav"));
    REQUIRE(out.size() == 2 * 1920u);
    // Frame 1 is sample frames 960..1919: the file's 960..1499, then silence.
    for (std::size_t i = 0; i < 1080; ++i)
        REQUIRE(out[i] == samples[1920 + i]);
    for (std::size_t i = 1080; i < out.size(); ++i)
        REQUIRE(out[i] == 0);
}

TEST_CASE("render --music FILE.mod --wav: silent until the note at row 8 (frame 48), silent after "
          "the song") {
    const std::string dir = fresh_dir("music_render_mod");
    write_text(dir + "/song.mod", test_mod());
    const auto r = run_knot("render --music " + q(dir + "/song.mod") + " --wav " +
                                q(dir + "/out.wav") + " --from 0 --to 499",
                            "music_render_mod");
    REQUIRE(r.status == 0);
    const std::vector<int> out = wav_samples(read_file(dir + "/out.wav"));
    REQUIRE(out.size() == 500 * 1920u);
    const auto loud = [&](int frame) {
        for (std::size_t i = static_cast<std::size_t>(frame) * 1920;
             i < static_cast<std::size_t>(frame + 1) * 1920; ++i)
            if (out[i] != 0) return true;
        return false;
    };
    for (int f = 0; f < 48; ++f)
        REQUIRE(!loud(f));
    CHECK(loud(48));
    CHECK(loud(431));
    for (int f = 432; f < 500; ++f)
        REQUIRE(!loud(f)); // 432 ticks of 20 ms: the song is over
}

TEST_CASE("an Ogg Vorbis file: 0.5 s of 440 Hz left and 660 Hz right, then silence") {
    // tests/tools/data/tone.ogg was made once with sox 14.4.2:
    //   sox -n -r 48000 -c 2 -C 0 tone.ogg synth 0.5 sine 440 sine 660 gain -6
    const std::string dir = fresh_dir("music_render_ogg");
    const std::string ogg = std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg";
    const auto r =
        run_knot("render --music " + q(ogg) + " --wav " + q(dir + "/out.wav") + " --from 0 --to 29",
                 "music_render_ogg");
    REQUIRE(r.status == 0);
    const std::vector<int> out = wav_samples(read_file(dir + "/out.wav"));
    REQUIRE(out.size() == 30 * 1920u);
    int crossings[2] = {0, 0}, peak[2] = {0, 0};
    for (std::size_t i = 2; i < 48000; ++i) {
        crossings[i % 2] += (out[i - 2] < 0) != (out[i] < 0);
        peak[i % 2] = std::max(peak[i % 2], std::abs(out[i]));
    }
    // Two sign changes a cycle: 220 cycles of 440 Hz, 330 of 660 Hz in 0.5 s.
    CHECK(crossings[0] >= 438);
    CHECK(crossings[0] <= 441);
    CHECK(crossings[1] >= 658);
    CHECK(crossings[1] <= 661);
    // -6 dB of full scale is 16423; Vorbis at quality 0 is within 10 % of it.
    for (const int p : peak) {
        CHECK(p > 14800);
        CHECK(p < 18100);
    }
    for (std::size_t i = 48000; i < out.size(); ++i)
        REQUIRE(out[i] == 0);
}

TEST_CASE("a bad music file: one line naming it, exit 1, nothing written, no window") {
    const std::string dir = fresh_dir("music_bad");
    const std::string in = dir + "/in";
    std::filesystem::create_directories(in);
    const std::string wav = wav16(1, 48000, std::vector<int>(100, 7));
    const std::string ogg = read_file(std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg");
    // Where its pages start ("OggS"): the errors name the page and its first byte.
    std::vector<std::size_t> pages;
    for (std::size_t at = ogg.find("OggS"); at != std::string::npos; at = ogg.find("OggS", at + 1))
        pages.push_back(at);
    REQUIRE(pages.size() == 3); // the Vorbis headers, the setup, the sound
    std::string damaged_ogg = ogg;
    damaged_ogg[pages[2] + 200] = static_cast<char>(damaged_ogg[pages[2] + 200] ^ 0x55);
    const std::string page3 = "(page 3, byte " + std::to_string(pages[2]) + ")";
    std::string no_rate = wav;
    std::memset(&no_rate[24], 0, 4); // the sample rate field
    // A data chunk claiming 1.5 GB, and a fmt chunk claiming 4 GB: SDL would
    // allocate the claimed size before reading (the WAV fuzzer's first find).
    std::string huge_data = wav;
    huge_data.replace(40, 4, std::string("\x00\x02\x5e\x5e", 4)); // 0x5e5e0200
    std::string huge_fmt = wav;
    huge_fmt.replace(16, 4, std::string("\xff\xff\xff\xff", 4));
    // A WAV written to a pipe: its sizes never filled in (as ffmpeg and sox leave them).
    std::string piped = wav;
    piped.replace(4, 4, std::string(4, '\xff'));
    piped.replace(40, 4, std::string(4, '\xff'));
    const std::string mod = test_mod();
    struct Case {
        std::string name, bytes, why;
    };
    const std::vector<Case> cases = {
        {"empty.wav", "", "the music file is empty"},
        // SDL's own words follow "SDL: " (they differ between SDL versions).
        {"header.wav", wav.substr(0, 30),
         "the WAV file is cut short (its 'fmt ' chunk at byte 12 claims 16 bytes, the file has 10 "
         "after it)"},
        {"cut.wav", wav.substr(0, 100),
         "the WAV file is cut short (its 'data' chunk at byte 36 claims 200 bytes, the file has 56 "
         "after it)"},
        {"huge.wav", huge_data,
         "the WAV file is cut short (its 'data' chunk at byte 36 claims 1583219200 bytes, the file "
         "has 200 after it)"},
        {"fmt.wav", huge_fmt,
         "the WAV file is cut short (its 'fmt ' chunk at byte 12 claims 4294967295 bytes, the file "
         "has 224 after it)"},
        {"piped.wav", piped,
         "the WAV file's data size was never filled in (0xffffffff, as in a WAV written to a "
         "pipe): rewrite it (sox in.wav out.wav)"},
        {"riff.wav", wav.substr(0, 12) + "fmt", "not a WAV file knot can read (SDL: "},
        {"rate.wav", no_rate, "not a WAV file knot can read (SDL: "},
        {"cut.ogg", ogg.substr(0, ogg.size() - 100), "the Ogg file is cut short " + page3},
        {"short.ogg", ogg.substr(0, 20), "the Ogg file is cut short (page 1, byte 0)"},
        {"damaged.ogg", damaged_ogg, "an Ogg page is damaged (its checksum is wrong) " + page3},
        {"cut.mod", mod.substr(0, 1084 + 500),
         "the MOD module is cut short (pattern 1 at byte 1084 needs 1024 bytes, the file has 500 "
         "after it)"},
        // Cut inside its sample's 64 bytes at 682 (test_music_file.cpp says
        // where the parts are): libxmp would play it with a shorter sample.
        {"cut.xm", xm_file("knot xm", 16, 4, 150, {{5, 49}}).substr(0, 700),
         "the XM module is cut short (sample 1 of instrument 1 at byte 682 needs 64 bytes, the "
         "file has 18 after it)"},
        {"nothing.mod", mod.substr(0, 1000),
         "not a music file knot reads (WAV, Ogg Vorbis, or a MOD, XM, S3M or IT module)"},
        {"text.xm", "this is not a module\n",
         "not a music file knot reads (WAV, Ogg Vorbis, or a MOD, XM, S3M or IT module)"},
    };
    std::vector<std::pair<std::string, std::string>> files; // path, expected stderr
    for (const Case& c : cases) {
        write_text(in + "/" + c.name, c.bytes);
        files.push_back({in + "/" + c.name, "knot: " + in + "/" + c.name + ": " + c.why + "\n"});
    }
    files.push_back(
        {in + "/missing.wav",
         "knot: " + in + "/missing.wav: cannot read the music file: No such file or directory\n"});
    files.push_back({in, "knot: " + in + ": cannot read the music file: it is a folder\n"});
    files.push_back(
        {"/dev/zero", "knot: /dev/zero: cannot read the music file: it is not a regular file\n"});
    const std::string out = dir + "/out";
    for (const auto& file : files) {
        // Named references: CAPTURE's lambda cannot take a structured binding in clang 14.
        const std::string& path = file.first;
        const std::string& err = file.second;
        CAPTURE(path);
        for (const std::string& args :
             {"render --music " + q(path) + " --wav " + q(out + ".wav") + " --from 0 --to 9",
              "render --music " + q(path) + " --out " + q(out) + " --from 0 --to 0",
              "render --music " + q(path) + " --y4m " + q(out + ".y4m") + " --from 0 --to 0",
              "play --music " + q(path) + " --frames 1"}) {
            CAPTURE(args);
            const auto r =
                run_knot_env("env SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy", args, "music_bad");
            CHECK(r.status == 1);
            CHECK(r.out == "");
            if (err.ends_with("(SDL: \n")) {
                CHECK(r.err.rfind(err.substr(0, err.size() - 1), 0) == 0);
                CHECK(r.err.ends_with(")\n"));
                CHECK(line_count(r.err) == 1);
            } else {
                CHECK(r.err == err);
            }
        }
    }
    CHECK(!exists(out));
    CHECK(!exists(out + ".wav"));
    CHECK(!exists(out + ".y4m"));
    std::size_t entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        entries += e.path() != in;
    CHECK(entries == 0); // no temporary files either
}

TEST_CASE("--music on a terminal: a note while the file decodes, erased before the bar or the "
          "error line") {
    // script(1) gives knot a terminal (lines end in "\r\n"); without one
    // there is no note (the exact stderr of the tests above).
    const std::string dir = fresh_dir("music_note");
    write_text(dir + "/song.mod", test_mod());
    write_text(dir + "/cut.xm", xm_file("knot xm", 16, 4, 150, {{5, 49}}).substr(0, 700));
    const std::string note = "decoding the music file ";
    for (const std::string name : {"song.mod", "cut.xm"}) {
        CAPTURE(name);
        const std::string tty = dir + "/tty.txt";
        const std::string knot = std::string("'") + KNOT_BINARY + "' render --music '" + dir + "/" +
                                 name + "' --wav '" + dir + "/out.wav' --from 0 --to 0";
        (void)std::system(
            ("script -qec \"" + knot + "\" /dev/null </dev/null >'" + tty + "'").c_str());
        const std::string out = read_file(tty);
        const std::string shown = note + name + " ...";
        // The note, then spaces over it, back at the start of the line.
        CHECK(out.rfind(shown + "\r" + std::string(shown.size(), ' ') + "\r", 0) == 0);
        const std::string after = out.substr(2 * shown.size() + 2);
        CHECK(after.find(note) == std::string::npos);
        if (name == "cut.xm")
            CHECK(after ==
                  "knot: " + dir +
                      "/cut.xm: the XM module is cut short (sample 1 of "
                      "instrument 1 at byte 682 needs 64 bytes, the file has 18 after it)\r\n");
        else
            CHECK(after.find("frames of sound 100%") != std::string::npos);
    }
}

TEST_CASE("--music in the help of play and render; an empty --music is a usage error") {
    for (const std::string cmd : {"play", "render"}) {
        const auto help = run_knot(cmd + " --help", "music_help");
        CHECK(help.status == 0);
        CHECK(help.out.find("--music FILE") != std::string::npos);
        CHECK(help.out.find("MOD/XM/S3M/IT") != std::string::npos);
        const auto empty = run_knot(cmd + " --music ''", "music_empty");
        CHECK(empty.status == 2);
        CHECK(empty.err == "knot: empty value for --music (see knot " + cmd + " --help)\n");
    }
}
