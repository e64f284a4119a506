// --music files decoded in process: WAVs and a MOD the test writes itself,
// checked against values worked out here from the formats (a double model of
// the resampler; rows of 6 ticks of 20 ms at speed 6 and 125 bpm).
#include "splines/timeline.hpp"
#include "tests/tools/music_test_files.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/music_decoders.hpp"
#include "tools/music_file.hpp"
#include "tools/pcm.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace knot;
using namespace knot::cli;
using namespace knot::test;

namespace {

constexpr int kValues = 1920; // one video frame: 960 stereo sample frames

std::string write_music(const std::string& name, const std::string& bytes) {
    const std::string path = fresh_dir("music_file_" + name) + "/" + name;
    write_text(path, bytes);
    return path;
}

// load_music_file's one-line refusal of path, or "loaded".
std::string refusal(const std::string& path) {
    try {
        (void)load_music_file(path);
        return "loaded";
    } catch (const std::runtime_error& e) {
        return e.what();
    }
}

std::vector<std::int16_t> frame_of(Soundtrack& s, Frame k) {
    std::vector<std::int16_t> out(kValues, 12345);
    s.render_frame(k, out.data());
    return out;
}

bool silent(const std::vector<std::int16_t>& v) {
    for (const std::int16_t s : v)
        if (s != 0) return false;
    return true;
}

// The resampler's definition in doubles: linear interpolation at i * rate /
// 48000, the last source sample held, rounded half up.
double model(const std::vector<int>& src, int rate, std::int64_t i) {
    const double p = static_cast<double>(i) * rate / 48000.0;
    const std::size_t n = static_cast<std::size_t>(std::floor(p));
    const double f = p - std::floor(p);
    const double a = src[n], b = src[std::min(n + 1, src.size() - 1)];
    return a * (1 - f) + b * f;
}

// load_music_file(path) in a fresh process (this test binary again, its heap
// empty) whose address space may grow by at most `extra` bytes past its size
// when it starts the load: 0 when it loaded, 1 when it was refused with one
// line naming the file, 2 for anything else. The child runs the test case
// "a load within a memory limit" below.
[[maybe_unused]] int load_within(const std::string& path,
                                 long long extra) { // unused under ASan and TSan
    std::cout.flush(); // nothing of the parent's output left to print twice
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setenv("KNOT_TEST_LOAD_PATH", path.c_str(), 1);
        ::setenv("KNOT_TEST_LOAD_EXTRA", std::to_string(extra).c_str(), 1);
        if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(4); // doctest's banner
        ::execl("/proc/self/exe", "/proc/self/exe", "-tc=a load within a memory limit", nullptr);
        ::_exit(4);
    }
    int status = 0;
    REQUIRE(pid > 0);
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) <= 2);
    return WEXITSTATUS(status);
}

} // namespace

TEST_CASE("a 24000 Hz mono 16-bit WAV: both sides, the ramp interpolated, 960 samples a frame, "
          "silence after") {
    std::vector<int> ramp;
    for (int n = 0; n < 4800; ++n)
        ramp.push_back(5 * n - 12000);
    const std::string path = write_music("ramp.wav", wav16(1, 24000, ramp));
    const MusicFile music = load_music_file(path);
    REQUIRE(music.pcm.size() == 9600 * 2); // 0.2 s at 48000 Hz: 10 frames
    CHECK(music.frames.empty());
    CHECK(music.summary == "ramp.wav: WAV, 24000 Hz mono, 0:00");
    // Even outputs are the source samples, odd ones halfway (5 n - 12000 + 2.5, rounded up).
    for (std::int64_t i = 0; i < 9599; ++i) {
        CAPTURE(i);
        const int expected = i % 2 == 0 ? 5 * static_cast<int>(i / 2) - 12000
                                        : 5 * static_cast<int>(i / 2) - 12000 + 3;
        REQUIRE(music.pcm[static_cast<std::size_t>(2 * i)] == expected);
        REQUIRE(music.pcm[static_cast<std::size_t>(2 * i + 1)] == expected);
    }
    CHECK(music.pcm[2 * 9599] == 5 * 4799 - 12000); // past the last source sample it is held

    const auto sound = make_music_soundtrack(std::make_shared<MusicFile>(music));
    const auto f3 = frame_of(*sound, 3);
    CHECK(f3[0] == 5 * 1440 - 12000);               // output 2880 is source 1440
    CHECK(f3[kValues - 1] == 5 * 1919 - 12000 + 3); // output 3839 is halfway after source 1919
    CHECK(!silent(frame_of(*sound, 9)));
    CHECK(silent(frame_of(*sound, 10)));
    CHECK(silent(frame_of(*sound, 100000)));
    CHECK(silent(frame_of(*sound, -1)));
    CHECK(sound->position(5).order == -1);
    CHECK(sound->describe() == "ramp.wav: WAV, 24000 Hz mono, 0:00");
}

TEST_CASE("a 48000 Hz stereo WAV is kept sample for sample; a partial last frame ends in silence") {
    std::vector<int> samples;
    for (int n = 0; n < 1000; ++n) {
        samples.push_back((n * 37) % 20000 - 10000);
        samples.push_back(-(n * 11) % 30000);
    }
    const MusicFile music = load_music_file(write_music("stereo.wav", wav16(2, 48000, samples)));
    REQUIRE(music.pcm.size() == samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
        REQUIRE(music.pcm[i] == samples[i]);
    const auto sound = make_music_soundtrack(std::make_shared<MusicFile>(music));
    const auto f1 = frame_of(*sound, 1);
    for (int i = 0; i < 80; ++i)
        CHECK(f1[static_cast<std::size_t>(i)] == samples[static_cast<std::size_t>(1920 + i)]);
    for (int i = 80; i < kValues; ++i)
        REQUIRE(f1[static_cast<std::size_t>(i)] == 0);
    CHECK(music.summary == "stereo.wav: WAV, 48000 Hz stereo, 0:00");
}

TEST_CASE("a 44100 Hz stereo WAV matches the resampler's double model") {
    // Samples are multiples of 32 and the fraction a multiple of 300/48000
    // (gcd(44100, 48000) = 300), so outputs land on fifths, never halfway.
    std::vector<int> left, right, both;
    for (int n = 0; n < 4410; ++n) {
        left.push_back(32 * static_cast<int>(std::lround(625 * std::sin(n * 0.0627))));
        right.push_back(32 * ((n * 7919) % 301 - 150));
        both.push_back(left.back());
        both.push_back(right.back());
    }
    const MusicFile music = load_music_file(write_music("cd.wav", wav16(2, 44100, both)));
    REQUIRE(music.pcm.size() == 4800 * 2); // floor(4410 * 48000 / 44100)
    for (std::int64_t i = 0; i < 4800; ++i) {
        CAPTURE(i);
        for (int side = 0; side < 2; ++side) {
            const double v = model(side == 0 ? left : right, 44100, i);
            REQUIRE(std::abs(v - std::floor(v) - 0.5) >
                    1e-6); // no tie the double model could round either way
            REQUIRE(music.pcm[static_cast<std::size_t>(2 * i + side)] ==
                    static_cast<int>(std::floor(v + 0.5)));
        }
    }
}

TEST_CASE(
    "8-bit and float WAVs become 16-bit: (u - 128) * 256, and f * 32768 rounded and clamped") {
    const std::string u8 = wav_file(1, 1, 48000, 8, std::string{'\x00', '\x80', '\xc8', '\xff'});
    const MusicFile a = load_music_file(write_music("u8.wav", u8));
    REQUIRE(a.pcm.size() == 8);
    CHECK(a.pcm == std::vector<std::int16_t>{-32768, -32768, 0, 0, 18432, 18432, 32512, 32512});

    std::string data;
    for (const float f : {0.5f, -1.0f, 2.0f, 0.25f, -0.00002f, 1.0f}) {
        std::uint32_t bits = 0;
        std::memcpy(&bits, &f, 4);
        put_le(data, bits, 4);
    }
    const MusicFile b = load_music_file(write_music("float.wav", wav_file(3, 2, 48000, 32, data)));
    // -0.00002 * 32768 = -0.655..., rounded to -1.
    CHECK(b.pcm == std::vector<std::int16_t>{16384, -32768, 32767, 8192, -1, 32767});
}

namespace {

// The tests' random bytes: a fixed-seed LCG (Numerical Recipes' constants).
struct Lcg {
    std::uint32_t seed;
    std::uint32_t next() {
        seed = seed * 1664525u + 1013904223u;
        return seed >> 8;
    }
};

// IMA ADPCM decoded as its definition says (the IMA's step and index
// tables): each nibble moves the sample by step/8 plus step, step/2, step/4
// for its bits 2, 1, 0, down for bit 3, clamped to 16 bits.
std::vector<int> ima_decode(const std::string& data, int channels, int block_align) {
    static const int steps[89] = {
        7,     8,     9,     10,    11,    12,    13,    14,    16,    17,    19,   21,    23,
        25,    28,    31,    34,    37,    41,    45,    50,    55,    60,    66,   73,    80,
        88,    97,    107,   118,   130,   143,   157,   173,   190,   209,   230,  253,   279,
        307,   337,   371,   408,   449,   494,   544,   598,   658,   724,   796,  876,   963,
        1060,  1166,  1282,  1411,  1552,  1707,  1878,  2066,  2272,  2499,  2749, 3024,  3327,
        3660,  4026,  4428,  4871,  5358,  5894,  6484,  7132,  7845,  8630,  9493, 10442, 11487,
        12635, 13899, 15289, 16818, 18500, 20350, 22385, 24623, 27086, 29794, 32767};
    static const int moves[8] = {-1, -1, -1, -1, 2, 4, 6, 8};
    const auto byte = [&data](std::size_t i) { return static_cast<unsigned char>(data[i]); };
    const int per_block = (block_align / channels - 4) * 2 + 1;
    std::vector<int> out;
    for (std::size_t b = 0; b + static_cast<std::size_t>(block_align) <= data.size();
         b += static_cast<std::size_t>(block_align)) {
        std::vector<std::vector<int>> ch(static_cast<std::size_t>(channels));
        for (int c = 0; c < channels; ++c) {
            const std::size_t h = b + 4 * static_cast<std::size_t>(c);
            int sample = static_cast<std::int16_t>(byte(h) | byte(h + 1) << 8);
            int index = byte(h + 2);
            auto& s = ch[static_cast<std::size_t>(c)];
            s.push_back(sample);
            // Groups of 4 bytes (8 nibbles, low nibble first) take turns by channel.
            for (int g = 0; 8 * g + 1 < per_block; ++g) {
                const std::size_t at = b + 4 * static_cast<std::size_t>(channels) +
                                       4 * static_cast<std::size_t>(g * channels + c);
                for (int k = 0; k < 8; ++k) {
                    const int n =
                        (byte(at + static_cast<std::size_t>(k / 2)) >> (4 * (k % 2))) & 15;
                    const int step = steps[index];
                    int diff = step >> 3;
                    if (n & 4) diff += step;
                    if (n & 2) diff += step >> 1;
                    if (n & 1) diff += step >> 2;
                    sample = std::clamp(n & 8 ? sample - diff : sample + diff, -32768, 32767);
                    index = std::clamp(index + moves[n & 7], 0, 88);
                    s.push_back(sample);
                }
            }
        }
        for (int i = 0; i < per_block; ++i)
            for (int c = 0; c < channels; ++c)
                out.push_back(ch[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)]);
    }
    return out;
}

} // namespace

TEST_CASE("an IMA ADPCM WAV decodes to the format's definition, block for block, however SDL "
          "is given it") {
    // 200 stereo blocks of 2048 bytes (2041 sample frames each): more than
    // one of the 256 KiB pieces SDL decodes at a time.
    Lcg r{99};
    std::string data;
    for (int b = 0; b < 200; ++b) {
        for (int c = 0; c < 2; ++c) {
            put_le(data, r.next() & 0xffff, 2);
            put_le(data, r.next() % 89, 1);
            put_le(data, 0, 1);
        }
        for (int i = 8; i < 2048; ++i)
            data += static_cast<char>(r.next() & 0xff);
    }
    const std::vector<int> expected = ima_decode(data, 2, 2048);
    REQUIRE(expected.size() == 2 * 200 * 2041u);
    const MusicFile music =
        load_music_file(write_music("ima.wav", ima_adpcm_wav(2, 48000, 2048, data)));
    REQUIRE(music.pcm.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CAPTURE(i);
        REQUIRE(music.pcm[i] == expected[i]);
    }
    CHECK(music.summary == "ima.wav: WAV, 48000 Hz stereo, 0:08");
}

namespace {

// MS ADPCM decoded as Microsoft's definition says: each sample predicted
// from the last two by the block's coefficient pair, (s1 c1 + s2 c2) / 256,
// plus the signed nibble times delta, clamped to 16 bits; delta adapts by
// the table / 256, at least 16. The header's sample 2 comes out first.
std::vector<int> ms_decode(const std::string& data, int channels, int block_align) {
    static const int coefficients[7][2] = {{256, 0}, {512, -256}, {0, 0},     {192, 64},
                                           {240, 0}, {460, -208}, {392, -232}};
    static const int adapt[16] = {230, 230, 230, 230, 307, 409, 512, 614,
                                  768, 614, 512, 409, 307, 230, 230, 230};
    const auto byte = [&data](std::size_t i) { return static_cast<unsigned char>(data[i]); };
    const auto s16 = [&](std::size_t i) {
        return static_cast<std::int16_t>(byte(i) | byte(i + 1) << 8);
    };
    const std::size_t ch = static_cast<std::size_t>(channels);
    std::vector<int> out;
    for (std::size_t b = 0; b + static_cast<std::size_t>(block_align) <= data.size();
         b += static_cast<std::size_t>(block_align)) {
        std::vector<int> c1(ch), c2(ch), delta(ch), s1(ch), s2(ch);
        for (std::size_t c = 0; c < ch; ++c) {
            c1[c] = coefficients[byte(b + c)][0];
            c2[c] = coefficients[byte(b + c)][1];
            delta[c] = s16(b + ch + 2 * c);
            s1[c] = s16(b + 3 * ch + 2 * c);
            s2[c] = s16(b + 5 * ch + 2 * c);
        }
        for (std::size_t c = 0; c < ch; ++c)
            out.push_back(s2[c]);
        for (std::size_t c = 0; c < ch; ++c)
            out.push_back(s1[c]);
        std::size_t c = 0;
        for (std::size_t i = b + 7 * ch; i < b + static_cast<std::size_t>(block_align); ++i)
            for (const int nibble : {byte(i) >> 4, byte(i) & 15}) {
                const int signed_nibble = nibble >= 8 ? nibble - 16 : nibble;
                const int v =
                    std::clamp((s1[c] * c1[c] + s2[c] * c2[c]) / 256 + signed_nibble * delta[c],
                               -32768, 32767);
                delta[c] = std::max(16, delta[c] * adapt[nibble] / 256);
                REQUIRE(delta[c] <= 65535); // where the definition stops (the test keeps below)
                s2[c] = s1[c];
                s1[c] = v;
                out.push_back(v);
                c = (c + 1) % ch;
            }
    }
    return out;
}

} // namespace

TEST_CASE("an MS ADPCM WAV decodes to the format's definition, block for block, however SDL is "
          "given it") {
    // 1100 mono blocks of 256 bytes (500 samples each): more than one of the
    // 256 KiB pieces. Nibbles whose delta shrinks (230) or grows little (307),
    // so delta stays where the definition holds.
    Lcg r{7};
    static const int nibbles[9] = {0, 1, 2, 3, 4, 12, 13, 14, 15};
    std::string data;
    for (int b = 0; b < 1100; ++b) {
        put_le(data, r.next() % 7, 1);         // predictor
        put_le(data, 16 + r.next() % 2000, 2); // delta
        put_le(data, r.next() & 0xffff, 2);    // sample 1
        put_le(data, r.next() & 0xffff, 2);    // sample 2
        for (int i = 7; i < 256; ++i)
            data += static_cast<char>(nibbles[r.next() % 9] << 4 | nibbles[r.next() % 9]);
    }
    const std::vector<int> expected = ms_decode(data, 1, 256);
    REQUIRE(expected.size() == 1100 * 500u);
    const MusicFile music =
        load_music_file(write_music("ms.wav", ms_adpcm_wav(1, 48000, 256, data)));
    REQUIRE(music.pcm.size() == 2 * expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CAPTURE(i);
        REQUIRE(music.pcm[2 * i] == expected[i]);
        REQUIRE(music.pcm[2 * i + 1] == expected[i]);
    }
}

TEST_CASE("a WAV with an odd-sized or 5000-byte fmt chunk and other chunks before its data decodes "
          "sample for sample") {
    // SDL reads at most 1046 bytes of a fmt chunk; the pieces it is given
    // copy that much of it, padded to an even size as chunks are.
    std::vector<int> samples;
    for (int n = 0; n < 3000; ++n)
        samples.push_back((n * 7717) % 60001 - 30000);
    std::string data;
    for (const int v : samples)
        put_le(data, static_cast<std::uint32_t>(v) & 0xffff, 2);
    for (const std::size_t extra : {std::size_t{1}, std::size_t{5000}}) {
        CAPTURE(extra);
        std::string fmt = fmt_fields(1, 1, 48000, 96000, 2, 16) + std::string(extra, '\x55');
        std::string wav = riff_wav(fmt, data);
        // A LIST chunk of 3 bytes (and its pad byte) between fmt and data.
        const std::size_t at = wav.find("data");
        wav.insert(at, std::string("LIST\x03\0\0\0abc\0", 12));
        if (extra % 2) wav.insert(at, 1, '\0'); // the odd fmt chunk's pad byte
        const MusicFile music = load_music_file(write_music("chunks.wav", wav));
        REQUIRE(music.pcm.size() == 2 * samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i)
            REQUIRE(music.pcm[2 * i] == samples[i]);
    }
}

TEST_CASE("a WAV's RIFF size is not read: smaller than its chunks, 0 or larger than the file, the "
          "WAV plays its data chunk sample for sample") {
    // Like the fact chunk's length, the RIFF size repeats what the chunks
    // say; a recorder or converter that left it wrong leaves the sound whole
    // (sox and ffmpeg play such files). The data chunk's size is what counts:
    // a data chunk the file cannot hold is refused (the bad file tests).
    std::vector<int> samples;
    for (int n = 0; n < 1000; ++n)
        samples.push_back(n * 61 - 30000);
    const std::string good = wav16(1, 48000, samples);
    REQUIRE(read_le(good, 4, 4) == good.size() - 8);
    // 4: "WAVE" alone; 20: ends inside the fmt chunk; 36: before the data
    // chunk's header.
    for (const std::uint32_t riff :
         {0u, 4u, 20u, 36u, static_cast<std::uint32_t>(good.size() - 9), 0xfffffff0u}) {
        CAPTURE(riff);
        std::string wav = good;
        for (int i = 0; i < 4; ++i)
            wav[4 + static_cast<std::size_t>(i)] = static_cast<char>((riff >> (8 * i)) & 0xff);
        const MusicFile music = load_music_file(write_music("riff.wav", wav));
        REQUIRE(music.pcm.size() == 2 * samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i)
            REQUIRE(music.pcm[2 * i] == samples[i]);
        CHECK(music.summary == "riff.wav: WAV, 48000 Hz mono, 0:00");
    }
}

TEST_CASE("24- and 32-bit WAVs keep their top 16 bits") {
    const std::string b24 =
        wav_file(1, 1, 48000, 24, std::string("\x56\x34\x12\x00\x00\x80\xff\xff\x7f", 9));
    CHECK(load_music_file(write_music("b24.wav", b24)).pcm ==
          std::vector<std::int16_t>{0x1234, 0x1234, -32768, -32768, 32767, 32767});
    const std::string b32 =
        wav_file(1, 1, 48000, 32, std::string("\x78\x56\x34\x12\xff\xff\xff\xff", 8));
    CHECK(load_music_file(write_music("b32.wav", b32)).pcm ==
          std::vector<std::int16_t>{0x1234, 0x1234, -1, -1});
}

TEST_CASE("a 4-channel WAV keeps its first two channels (front left, front right)") {
    std::vector<int> samples;
    for (int n = 0; n < 10; ++n)
        for (const int c : {1000, -2000, 3000, -4000})
            samples.push_back(c + n);
    const MusicFile music = load_music_file(write_music("quad.wav", wav16(4, 48000, samples)));
    REQUIRE(music.pcm.size() == 20);
    for (int n = 0; n < 10; ++n) {
        CHECK(music.pcm[static_cast<std::size_t>(2 * n)] == 1000 + n);
        CHECK(music.pcm[static_cast<std::size_t>(2 * n + 1)] == -2000 + n);
    }
    CHECK(music.summary == "quad.wav: WAV, 48000 Hz 4 channels, 0:00");
}

TEST_CASE("damaged music files are refused with one line or played, never a crash") {
    // Deterministic damage (a fixed-seed LCG): bytes flipped, files cut. Run
    // under scripts/test --sanitize this is a small fuzz of the three decoders.
    const std::string ogg = read_file(std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg");
    std::vector<int> ramp;
    for (int n = 0; n < 2000; ++n)
        ramp.push_back(n * 13 - 13000);
    const std::string files[] = {wav16(2, 22050, ramp), ogg, test_mod()};
    std::uint32_t seed = 12345;
    const auto next = [&seed](std::uint32_t n) {
        seed = seed * 1664525u + 1013904223u;
        return (seed >> 8) % n;
    };
    int refused = 0, played = 0;
    for (const std::string& base : files) {
        for (int round = 0; round < 150; ++round) {
            std::string bytes = base;
            if (round % 3 == 0) bytes.resize(next(static_cast<std::uint32_t>(bytes.size())) + 1);
            const int flips = 1 + static_cast<int>(next(8));
            for (int i = 0; i < flips; ++i) {
                // Mostly the headers, where a decoder trusts what it reads.
                const std::uint32_t span = static_cast<std::uint32_t>(
                    std::min<std::size_t>(bytes.size(), round % 2 ? 1200 : bytes.size()));
                bytes[next(span)] = static_cast<char>(next(256));
            }
            const std::string path = write_music("damaged", bytes);
            try {
                const MusicFile m = load_music_file(path);
                CHECK(m.pcm.size() % 2 == 0);
                CHECK(m.pcm.size() <= static_cast<std::size_t>(2 * kMaxMusicSeconds * 48000));
                ++played;
            } catch (const std::runtime_error& e) {
                const std::string what = e.what();
                CHECK(what.rfind(path + ": ", 0) == 0);
                CHECK(what.find('\n') == std::string::npos);
                ++refused;
            }
        }
    }
    CHECK(refused > 0);
    CHECK(played + refused == 450);
}

TEST_CASE("an Ogg whose Vorbis setup claims huge codebooks is refused at stb_vorbis's memory cap, "
          "in one line") {
    // 256 codebooks of 1024 entries of 10 bits (a whole Huffman tree: ordered
    // lengths, all 10), 30 dimensions and lookup type 1 with one value:
    // stb_vorbis expands each to 1024 x 30 floats, 120 KiB, so the 4.7 KB
    // header asks for 30 MiB. It stops at its 16 MiB.
    VorbisBits b;
    b.put(255, 8); // 256 codebooks
    for (int c = 0; c < 256; ++c) {
        b.put(0x564342, 24); // "BCV"
        b.put(30, 16);       // dimensions
        b.put(1024, 24);     // entries
        b.put(1, 1);         // ordered lengths
        b.put(9, 5);         // from length 10
        b.put(1024, 11);     // 1024 entries of it (ilog(1024) = 11 bits)
        b.put(1, 4);         // lookup type 1
        b.put(0, 32);        // minimum value
        b.put(0, 32);        // delta
        b.put(0, 4);         // 1 bit a value
        b.put(0, 1);         // not a sequence
        b.put(0, 1);         // the one value (1024^(1/30) < 2)
    }
    const std::string path = write_music("codebooks.ogg", vorbis_headers(2, 44100, b.bytes));
    CHECK(refusal(path) == path +
                               ": its Vorbis setup asks for more than 16 MiB of memory (real music "
                               "needs under 1 MiB): a damaged file");
}

TEST_CASE("an Ogg Vorbis file of 0 or 255 channels, or at a rate outside 8000..192000 Hz, says so "
          "in one line") {
    struct Case {
        int channels;
        std::uint32_t rate;
        std::string why;
    };
    for (const Case& c :
         {Case{0, 44100, "an Ogg Vorbis file of 0 channels"},
          Case{17, 44100, "an Ogg Vorbis file of 17 channels (knot reads at most 16)"},
          Case{255, 44100, "an Ogg Vorbis file of 255 channels (knot reads at most 16)"},
          Case{2, 0, "an Ogg Vorbis file at 0 Hz (knot plays 8000 to 192000 Hz)"},
          Case{2, 7999, "an Ogg Vorbis file at 7999 Hz (knot plays 8000 to 192000 Hz)"},
          // Ten minutes at 1 MHz took stb_vorbis tens of seconds.
          Case{2, 192001, "an Ogg Vorbis file at 192001 Hz (knot plays 8000 to 192000 Hz)"},
          Case{2, 1000000, "an Ogg Vorbis file at 1000000 Hz (knot plays 8000 to 192000 Hz)"},
          Case{2, 4000000000u,
               "an Ogg Vorbis file at 4000000000 Hz (knot plays 8000 to 192000 Hz)"}}) {
        const std::string path = write_music("id.ogg", vorbis_headers(c.channels, c.rate, ""));
        CAPTURE(c.why);
        CHECK(refusal(path) == path + ": " + c.why);
    }
    // The ends of the range play: tests/tools/data/tone.ogg (0.5 s at 48000
    // Hz, 24000 sample frames) with its rate changed, its first page's
    // checksum made again, lasts 24000 / rate seconds.
    const std::string tone = read_file(std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg");
    const std::size_t rate_at = 27 + static_cast<unsigned char>(tone[26]) + 12;
    REQUIRE(read_le(tone, rate_at, 4) == 48000);
    for (const std::uint32_t rate : {8000u, 192000u}) {
        CAPTURE(rate);
        std::string ogg = tone;
        for (int i = 0; i < 4; ++i)
            ogg[rate_at + static_cast<std::size_t>(i)] =
                static_cast<char>((rate >> (8 * i)) & 0xff);
        const std::size_t second = ogg.find("OggS", 4);
        std::string page = ogg.substr(0, second);
        page.replace(22, 4, std::string(4, '\0'));
        const std::uint32_t crc = ogg_crc(page);
        for (int i = 0; i < 4; ++i)
            ogg[22 + static_cast<std::size_t>(i)] = static_cast<char>((crc >> (8 * i)) & 0xff);
        const MusicFile music = load_music_file(write_music("rate.ogg", ogg));
        CHECK(music.summary.find(": Ogg Vorbis, " + std::to_string(rate) + " Hz, 0:0") !=
              std::string::npos);
        // 24000 frames at `rate`, resampled to 48000 Hz: 24000 * 48000 / rate.
        CHECK(music.pcm.size() / 2 == 24000u * 48000u / rate);
    }
}

TEST_CASE("music longer than the longest knot plays is cut there, and the summary says so") {
    // 3 s of a 48000 Hz stereo ramp, cut at 2 s (decode_music's max_seconds,
    // 10 minutes in the command).
    std::vector<int> ramp;
    for (int i = 0; i < 3 * 48000 * 2; ++i)
        ramp.push_back(i % 20000 - 10000);
    const MusicFile wav = decode_music("dir/long.wav", wav16(2, 48000, ramp), 2);
    CHECK(wav.cut);
    REQUIRE(wav.pcm.size() == 2u * 2 * 48000);
    CHECK(std::equal(wav.pcm.begin(), wav.pcm.end(), ramp.begin()));
    CHECK(wav.summary ==
          "long.wav: WAV, 48000 Hz stereo, 0:02 (cut at 0:02, the longest knot plays)");
    // Exactly 2 s is not cut.
    ramp.resize(2 * 48000 * 2);
    const MusicFile whole = decode_music("whole.wav", wav16(2, 48000, ramp), 2);
    CHECK_FALSE(whole.cut);
    CHECK(whole.summary == "whole.wav: WAV, 48000 Hz stereo, 0:02");
    // A module's positions are cut with its sound: 432 frames of music
    // (test_mod) at 2 s keep 100, each the same as uncut.
    const MusicFile full = decode_music("test.mod", test_mod());
    const MusicFile cut = decode_music("test.mod", test_mod(), 2);
    CHECK_FALSE(full.cut);
    CHECK(cut.cut);
    REQUIRE(full.frames.size() == 432);
    REQUIRE(cut.frames.size() == 100);
    CHECK(cut.pcm.size() == 2u * 2 * 48000);
    for (std::size_t k = 0; k < cut.frames.size(); ++k) {
        CAPTURE(k);
        CHECK(cut.frames[k].row == full.frames[k].row);
        CHECK(cut.frames[k].order == full.frames[k].order);
    }
    CHECK(std::equal(cut.pcm.begin(), cut.pcm.end(), full.pcm.begin()));
}

TEST_CASE("an Ogg cut at a page's end or inside its segment table, and Opus in Ogg, say so in one "
          "line") {
    const std::string tone = read_file(std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg");
    const std::size_t third = tone.rfind("OggS"); // the sound's page, after the two headers'
    REQUIRE(third > 0);
    REQUIRE(static_cast<unsigned char>(tone[third + 26]) > 3); // segments: more than 30 - 27
    const std::string cases[][2] = {
        // Whole pages, but not the stream's last (its flag 4 never came).
        {tone.substr(0, third),
         "the Ogg file is cut short (its last page does not end the stream)"},
        // The third page's 27 header bytes whole, its segment table not.
        {tone.substr(0, third + 30),
         "the Ogg file is cut short (page 3, byte " + std::to_string(third) + ")"},
        // Whole, well-formed pages of another codec.
        {ogg_page({std::string("OpusHead\x01\x02\x38\x01\x80\xbb\0\0\0\0\0", 19)}, 2, 0) +
             ogg_page({std::string("OpusTags\0\0\0\0\0\0\0\0", 16)}, 4, 1),
         "not an Ogg Vorbis file knot can read: not Vorbis (Opus, FLAC and other codecs in Ogg "
         "are not read)"},
        // A skeleton (always beside another stream) says so before the streams are counted.
        {ogg_page({std::string("fishead\0\x03\0\0\0", 12)}, 2, 0) + tone,
         "an Ogg skeleton stream, not plain Vorbis (knot plays Ogg files of one Vorbis stream)"},
    };
    for (const auto& c : cases) {
        CAPTURE(c[1]);
        const std::string path = write_music("refused.ogg", c[0]);
        CHECK(refusal(path) == path + ": " + c[1]);
    }
}

TEST_CASE("an Ogg of several streams, chained or interleaved, is refused, not played in part") {
    const std::string tone = read_file(std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg");
    // Two files joined end to end: stb_vorbis would play the first alone.
    const std::string chained = write_music("chained.ogg", tone + tone);
    CHECK(refusal(chained) == chained +
                                  ": a chained Ogg file: a second stream follows the first (page "
                                  "4, byte " +
                                  std::to_string(tone.size()) +
                                  "); knot plays Ogg files of one Vorbis stream");
    // The second page of another stream (a video's, in a real file).
    std::string mixed = tone;
    const std::size_t second = mixed.find("OggS", 4);
    const std::size_t third = mixed.find("OggS", second + 4);
    REQUIRE(third != std::string::npos);
    mixed[second + 14] = static_cast<char>(mixed[second + 14] ^ 1);
    std::string page = mixed.substr(second, third - second);
    for (int i = 22; i < 26; ++i)
        page[static_cast<std::size_t>(i)] = 0;
    const std::uint32_t crc = ogg_crc(page);
    for (int i = 0; i < 4; ++i)
        mixed[second + 22 + static_cast<std::size_t>(i)] =
            static_cast<char>((crc >> (8 * i)) & 0xff);
    const std::string path = write_music("mixed.ogg", mixed);
    CHECK(refusal(path) == path +
                               ": an Ogg file of several streams (sound and video?) (page 2, "
                               "byte " +
                               std::to_string(second) +
                               "); knot plays Ogg files of one Vorbis stream");
}

TEST_CASE("an Ogg whose last page claims 2^40 samples gets room for its bytes, not for 10 "
          "minutes") {
    std::string ogg = read_file(std::string(KNOT_TEST_DATA_DIR) + "/tools/data/tone.ogg");
    const std::size_t last = ogg.rfind("OggS");
    ogg.replace(last + 6, 8, std::string("\0\0\0\0\0\x01\0\0", 8)); // granule 2^40
    std::string page = ogg.substr(last);
    page.replace(22, 4, std::string(4, '\0'));
    const std::uint32_t crc = ogg_crc(page);
    for (int i = 0; i < 4; ++i)
        ogg[last + 22 + static_cast<std::size_t>(i)] = static_cast<char>((crc >> (8 * i)) & 0xff);
    const MusicFile music = load_music_file(write_music("granule.ogg", ogg));
    CHECK(!music.pcm.empty());
    CHECK(music.pcm.size() <= 2 * 24000u); // at most its 0.5 s at 48000 Hz
    // 64 frames a byte of the file at most; the claim would have been 10 minutes.
    CHECK(music.pcm.capacity() <= 2 * 64 * ogg.size());
}

TEST_CASE("to_soundtrack_pcm: a constant stays constant at any rate; max_frames cuts") {
    for (const int rate : {8000, 11025, 22050, 32000, 44100, 96000}) {
        CAPTURE(rate);
        Pcm in{rate, 1, std::vector<std::int16_t>(static_cast<std::size_t>(rate), -1234)};
        const auto out = to_soundtrack_pcm(in, 1000000);
        REQUIRE(out.size() == 96000);
        for (const std::int16_t s : out)
            REQUIRE(s == -1234);
        CHECK(to_soundtrack_pcm(in, 100).size() == 200);
    }
}

TEST_CASE("Resampler: pushed in pieces of any size, the double model's samples; max_frames stops "
          "it") {
    // Samples are multiples of 32, so at these rates (fractions in sixths,
    // fifths, eightieths) outputs never land halfway (checked below).
    std::vector<int> left, right;
    std::vector<std::int16_t> both;
    for (int n = 0; n < 5000; ++n) {
        left.push_back(32 * static_cast<int>(std::lround(625 * std::sin(n * 0.0627))));
        right.push_back(32 * ((n * 7919) % 301 - 150));
        both.push_back(static_cast<std::int16_t>(left.back()));
        both.push_back(static_cast<std::int16_t>(right.back()));
    }
    for (const int rate : {8000, 44100, 88200}) {
        CAPTURE(rate);
        Resampler r(rate, 2, 1 << 30);
        std::int64_t at = 0;
        for (const std::int64_t piece : {1, 3, 2047, 2049, 1, 10000}) {
            const std::int64_t n = std::min<std::int64_t>(piece, 5000 - at);
            r.push(both.data() + 2 * at, n);
            at += n;
        }
        const std::vector<std::int16_t> out = r.finish();
        const std::int64_t frames = 5000LL * 48000 / rate;
        REQUIRE(out.size() == static_cast<std::size_t>(2 * frames));
        for (std::int64_t i = 0; i < frames; ++i)
            for (int side = 0; side < 2; ++side) {
                const double v = model(side == 0 ? left : right, rate, i);
                REQUIRE(std::abs(v - std::floor(v) - 0.5) > 1e-6);
                REQUIRE(out[static_cast<std::size_t>(2 * i + side)] ==
                        static_cast<int>(std::floor(v + 0.5)));
            }
        Resampler cut(rate, 2, 1000);
        cut.push(both.data(), 5000);
        CHECK(cut.full());
        const std::vector<std::int16_t> first = cut.finish();
        REQUIRE(first.size() == 2000);
        CHECK(std::equal(first.begin(), first.end(), out.begin()));
    }
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define KNOT_TEST_SANITIZER_MEMORY 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define KNOT_TEST_SANITIZER_MEMORY 1
#endif

// Address and Thread Sanitizer reserve their own memory outside any such
// limit: not there.
#if !defined(KNOT_TEST_SANITIZER_MEMORY)
TEST_CASE("a load within a memory limit") { // load_within's child; nothing to do otherwise
    const char* path = std::getenv("KNOT_TEST_LOAD_PATH");
    const char* extra = std::getenv("KNOT_TEST_LOAD_EXTRA");
    if (path == nullptr || extra == nullptr) return;
    ::mallopt(M_MMAP_THRESHOLD, 64 << 10); // large allocations are mappings the limit counts
    long long pages = 0;
    std::ifstream("/proc/self/statm") >> pages; // the address space's size, in pages
    const rlim_t limit = static_cast<rlim_t>(pages * ::sysconf(_SC_PAGESIZE) + std::atoll(extra));
    const rlimit r{limit, limit};
    if (::setrlimit(RLIMIT_AS, &r) != 0) ::_exit(3);
    try {
        (void)load_music_file(path);
        ::_exit(0);
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        ::_exit(what.rfind(std::string(path) + ": ", 0) == 0 && what.find('\n') == std::string::npos
                    ? 1
                    : 2);
    } catch (...) {
        ::_exit(2);
    }
}

TEST_CASE("a WAV at a rate far above 48000 Hz is resampled as it is decoded, not held whole") {
    // 32 MiB of 8-bit mono at 2147483647 Hz: 700 output frames. The file's
    // bytes take 32 MiB; SDL decodes 256 KiB of them at a time (a whole copy
    // took 32 MiB more); converting all of it to 16 bits before resampling
    // took 64 MiB more.
    const std::string path =
        write_music("fast.wav", wav_file(1, 1, 2147483647, 8, std::string(32 << 20, '\xc0')));
    const long long mib = 1 << 20;
    CHECK(load_within(path, 40 * mib) == 0);
    CHECK(load_within(path, 16 * mib) == 1); // reading the file fails: named
    const MusicFile m = load_music_file(path);
    CHECK(m.pcm.size() == 2 * ((32LL << 20) * 48000 / 2147483647));
    CHECK(m.pcm.front() == 16384);
}
TEST_CASE("an IMA ADPCM WAV is decoded a piece at a time: SDL's copy, 4 times the data, is never "
          "held whole") {
    // 2 MiB of mono blocks of 1024 bytes, each the sample 16384 held (step
    // index 0, nibbles 0: each moves it by 7 / 8 = 0), 2041 samples a block,
    // at 2147483647 Hz: 2048 x 2041 x 48000 / 2147483647 = 93 output frames.
    // SDL's whole decoded copy took 8 MiB besides the file's 2.
    std::string block(1024, '\0');
    block[1] = 0x40; // 16384
    std::string data;
    for (int b = 0; b < 2048; ++b)
        data += block;
    const std::string path = write_music("long_ima.wav", ima_adpcm_wav(1, 2147483647, 1024, data));
    const long long mib = 1 << 20;
    CHECK(load_within(path, 6 * mib) == 0);
    const MusicFile m = load_music_file(path);
    REQUIRE(m.pcm.size() == 2 * 93u);
    CHECK(std::all_of(m.pcm.begin(), m.pcm.end(), [](std::int16_t s) { return s == 16384; }));
}

#endif

TEST_CASE("a MOD the test builds: order and row at hand-computed frames, silence before the first "
          "note and after the end") {
    const std::string path = write_music("test.mod", test_mod());
    const MusicFile music = load_music_file(path);
    // 64 rows x 6 ticks + 16 rows x 3 ticks = 432 ticks of 20 ms (960 samples) = 432 video frames.
    REQUIRE(music.pcm.size() == 432u * kValues);
    CHECK(music.summary == "test.mod: MOD module 'knot test', 0:08");
    const auto sound = make_music_soundtrack(std::make_shared<MusicFile>(music));
    struct Case {
        Frame frame;
        int order, row, speed;
        std::int64_t beat;
    };
    // Speed 6 at 125 bpm: 6 ticks x 20 ms = 120 ms = 6 frames a row; after F03, 3 frames a row.
    for (const Case c :
         {Case{0, 0, 0, 6, 0}, Case{5, 0, 0, 6, 0}, Case{6, 0, 1, 6, 0}, Case{47, 0, 7, 6, 1},
          Case{48, 0, 8, 6, 2}, Case{383, 0, 63, 6, 15}, Case{384, 1, 0, 3, 16},
          Case{401, 1, 5, 3, 17}, Case{431, 1, 15, 3, 19}, Case{5000, 1, 15, 3, 19}}) {
        CAPTURE(c.frame);
        const MusicPosition p = sound->position(c.frame);
        CHECK(p.order == c.order);
        CHECK(p.row == c.row);
        CHECK(p.speed == c.speed);
        CHECK(p.bpm == 125);
        CHECK(p.beat == c.beat);
    }
    for (Frame k = 0; k < 48; ++k)
        REQUIRE(silent(frame_of(*sound, k)));
    CHECK(!silent(frame_of(*sound, 48)));
    CHECK(!silent(frame_of(*sound, 431)));
    CHECK(silent(frame_of(*sound, 432)));
}

namespace {

// A module built by the test, loaded: its length, where the song is at every
// video frame (rows of `row_samples` sample frames at 48000 Hz), silence to
// the sample frame `note` and sound within the tick from it.
void check_module(const MusicFile& music, std::int64_t frames, std::int64_t row_samples, int speed,
                  int bpm, std::int64_t note, std::int64_t tick) {
    REQUIRE(music.pcm.size() == static_cast<std::size_t>(2 * frames));
    const auto sound = make_music_soundtrack(std::make_shared<MusicFile>(music));
    for (Frame k = 0; k * 960 < frames; ++k) {
        CAPTURE(k);
        const MusicPosition p = sound->position(k);
        REQUIRE(p.order == 0);
        REQUIRE(p.row == k * 960 / row_samples);
        REQUIRE(p.speed == speed);
        REQUIRE(p.bpm == bpm);
    }
    for (std::int64_t i = 0; i < 2 * note; ++i)
        REQUIRE(music.pcm[static_cast<std::size_t>(i)] == 0);
    bool loud = false;
    for (std::int64_t i = 2 * note; i < 2 * (note + tick); ++i)
        loud = loud || music.pcm[static_cast<std::size_t>(i)] != 0;
    CHECK(loud);
    CHECK(silent(frame_of(*sound, static_cast<Frame>((frames + 959) / 960))));
}

// Panned to the centre: both sides the same, sample for sample.
bool centred(const MusicFile& music) {
    for (std::size_t i = 0; i < music.pcm.size(); i += 2)
        if (music.pcm[i] != music.pcm[i + 1]) return false;
    return true;
}

} // namespace

TEST_CASE("an XM and an IT the test builds: length, position at every frame, the note where rows "
          "x speed x 2.5 / bpm put it, centred") {
    struct Case {
        std::string name, bytes, summary;
        std::int64_t frames, row; // sample frames
        int speed, bpm;
        std::int64_t note, tick; // sample frames
    };
    // XM: a tick at 150 bpm is 2.5 / 150 s = 800 sample frames; a row 4
    // ticks, 3200; the song 16 rows, 51200 (1.07 s); row 5 starts at 16000.
    // IT: a tick at 120 bpm is 1000 sample frames; a row 5 ticks, 5000; the
    // song 32 rows, 160000 (3.3 s); row 7 starts at 35000.
    for (const Case& c :
         {Case{"song.xm", xm_file("knot xm", 16, 4, 150, {{5, 49}}),
               "song.xm: XM module 'knot xm', 0:01", 51200, 3200, 4, 150, 16000, 800},
          Case{"song.it", it_file("knot it", 32, 5, 120, {{7, 60}}),
               "song.it: IT module 'knot it', 0:03", 160000, 5000, 5, 120, 35000, 1000}}) {
        CAPTURE(c.name);
        const MusicFile music = load_music_file(write_music(c.name, c.bytes));
        CHECK(music.summary == c.summary);
        check_module(music, c.frames, c.row, c.speed, c.bpm, c.note, c.tick);
        CHECK(centred(music));
    }
}

TEST_CASE("an S3M the test builds: 64 rows at speed 3 and tempo 100, the note at row 10, on the "
          "left channel") {
    // A tick at 100 bpm is 2.5 / 100 s = 1200 sample frames; a row 3 ticks,
    // 3600; the pattern 64 rows, 230400 (4.8 s); row 10 starts at 36000.
    const MusicFile music =
        load_music_file(write_music("song.s3m", s3m_file("knot s3m", 3, 100, {{10, 0x40}})));
    CHECK(music.summary == "song.s3m: S3M module 'knot s3m', 0:04");
    check_module(music, 230400, 3600, 3, 100, 36000, 1200);
    // Made in room for the song's length (0.1 s more), not grown by doubling
    // (2400 values a tick: 614400).
    CHECK(music.pcm.capacity() <= music.pcm.size() + 2 * 4800);
    // Channel 0 is a left channel: louder on the left.
    long long left = 0, right = 0;
    for (std::size_t i = 0; i < music.pcm.size(); i += 2) {
        left += std::abs(music.pcm[i]);
        right += std::abs(music.pcm[i + 1]);
    }
    CHECK(left > 2 * right);
}

TEST_CASE("a broken XM, S3M or IT is one line naming it; a module of no orders holds no sound") {
    const std::string xm = xm_file("knot xm", 16, 4, 150, {{5, 49}});
    const std::string s3m = s3m_file("knot s3m", 3, 100, {{10, 0x40}});
    std::string no_patterns = xm, no_orders = xm, no_bpm = xm;
    no_patterns[70] = 0; // the pattern count
    no_orders[64] = 0;   // the song length
    no_bpm[78] = 0;      // the bpm: libxmp refuses one under 32
    struct Case {
        std::string name, bytes, why;
    };
    const std::string broken = "libxmp cannot load it (a broken or truncated module)";
    // Where the test files' parts are: see the next test case. With no
    // pattern the pattern's header at 336 is read as instrument 1's: 9 bytes
    // long, and 0x8080 samples (two empty cells, 0x80 each), whose headers
    // (40 bytes each) would follow at 345.
    for (const Case& c :
         {Case{"cut.xm", xm.substr(0, 345),
               "the XM module is cut short (pattern 1's data at byte 345 needs 34 bytes, the file "
               "has 0 after it)"},
          Case{"header.xm", xm.substr(0, 100),
               "the XM module is cut short (the header at byte 60 needs 276 bytes, the file has "
               "40 after it)"},
          Case{"patterns.xm", no_patterns,
               "the XM module is cut short (instrument 1's sample headers at byte 345 needs " +
                   std::to_string(0x8080 * 40) + " bytes, the file has 401 after it)"},
          Case{"bpm.xm", no_bpm, broken},
          Case{"cut.s3m", s3m.substr(0, 200),
               "the S3M module is cut short (instrument 1's sample at byte 272 needs 64 bytes, "
               "the file ends at byte 200)"},
          Case{"cut.it", it_file("knot it", 32, 5, 120, {{7, 60}}).substr(0, 250),
               "the IT module is cut short (sample 1's header at byte 202 needs 80 bytes, the "
               "file has 48 after it)"},
          Case{"orders.xm", no_orders, "the music file holds no sound (XM module 'knot xm')"}}) {
        const std::string path = write_music(c.name, c.bytes);
        CAPTURE(path);
        CHECK(refusal(path) == path + ": " + c.why);
    }
}

TEST_CASE("an XM, S3M or IT cut short inside an instrument or a sample's data is refused, naming "
          "the part (libxmp plays it silent or shorter); one that fits, or an XM stopping where "
          "an instrument would start, plays") {
    const std::string xm = xm_file("knot xm", 16, 4, 150, {{5, 49}});
    const std::string s3m = s3m_file("knot s3m", 3, 100, {{10, 0x40}});
    const std::string it = it_file("knot it", 32, 5, 120, {{7, 60}});
    // Where the parts of the test files are (music_test_files.hpp):
    // XM: 60 + 276 bytes of header; the pattern's 9-byte header and 34 bytes
    //   of cells (31 empty cells of 1 byte, the note's 3); instrument 1's
    //   263-byte header at 379; its sample's 40-byte header at 642, the
    //   sample's 64 bytes at 682.
    // S3M: instrument 1's 80 bytes at 112 (pointer 7), the pattern (69
    //   bytes) at 192, the sample's 64 bytes at 272 (pointer 17).
    // IT: sample 1's 80-byte header at 202, the pattern (8 + 36 bytes) at
    //   282, the sample's 64 bytes at 326.
    REQUIRE(xm.size() == 682 + 64);
    REQUIRE(s3m.size() == 272 + 64);
    REQUIRE(it.size() == 326 + 64);
    // ModPlug's ADPCM XM sample (byte 17 of its header 0xad): a 16-byte
    // table and 2 samples a byte, 48 bytes for 64 samples.
    std::string adpcm = xm;
    adpcm[642 + 17] = '\xad';
    // XM 1.03: instrument 1 (header and sample header) before the pattern,
    // the sample data after both (at 682 again).
    std::string old_xm =
        xm.substr(0, 336) + xm.substr(379, 263 + 40) + xm.substr(336, 43) + xm.substr(682);
    old_xm[58] = 3;
    // 16-bit samples: 128 bytes for the 64 samples.
    std::string wide_s3m = s3m, wide_it = it;
    wide_s3m[112 + 31] = 5;     // looped, 16-bit
    wide_it[202 + 18] = '\x13'; // a sample, 16-bit, looped
    // IT 2.14 compressed (flag 8): its data is blocks, each its byte count
    // in 2 bytes first. The sample's first bytes (64, 64) claim 0x4040.
    std::string packed = it;
    packed[202 + 18] = '\x19'; // a sample, compressed, looped
    std::string packed_fits = packed;
    packed_fits[326] = 62; // one block: 62 bytes, the rest of the file
    packed_fits[327] = 0;
    // A file cut short: the part that does not fit, where it starts, the
    // bytes it needs and those the file has from there (-1: the file ends
    // before it).
    struct Cut {
        std::string name, bytes, part;
        int at, needs, has;
    };
    for (const Cut& c : {
             Cut{"header.xm", xm.substr(0, 379 + 20), "instrument 1's header", 379, 29, 20},
             Cut{"instrument.xm", xm.substr(0, 379 + 100), "instrument 1's header", 379, 263, 100},
             Cut{"sample_header.xm", xm.substr(0, 642 + 39), "instrument 1's sample headers", 642,
                 40, 39},
             Cut{"sample.xm", xm.substr(0, 682 + 30), "sample 1 of instrument 1", 682, 64, 30},
             Cut{"no_sample.xm", xm.substr(0, 682), "sample 1 of instrument 1", 682, 64, 0},
             Cut{"adpcm.xm", adpcm.substr(0, 682 + 40), "sample 1 of instrument 1", 682, 48, 40},
             Cut{"old.xm", old_xm.substr(0, 682 + 30), "the sample data", 682, 64, 30},
             Cut{"sample.s3m", s3m.substr(0, 272 + 10), "instrument 1's sample", 272, 64, 10},
             Cut{"no_sample.s3m", s3m.substr(0, 265), "instrument 1's sample", 272, 64, -1},
             Cut{"wide.s3m", wide_s3m, "instrument 1's sample", 272, 128, 64},
             Cut{"sample.it", it.substr(0, 326 + 20), "sample 1's data", 326, 64, 20},
             Cut{"wide.it", wide_it, "sample 1's data", 326, 128, 64},
             Cut{"packed.it", packed, "sample 1's compressed data", 328, 0x4040, 62},
         }) {
        const std::string path = write_music(c.name, c.bytes);
        CAPTURE(path);
        std::string kind = c.name.substr(c.name.find('.') + 1);
        for (char& ch : kind)
            if (ch >= 'a' && ch <= 'z') ch = static_cast<char>(ch - 'a' + 'A');
        CHECK(refusal(path) ==
              path + ": the " + kind + " module is cut short (" + c.part + " at byte " +
                  std::to_string(c.at) + " needs " + std::to_string(c.needs) + " bytes, " +
                  (c.has < 0 ? "the file ends at byte " + std::to_string(c.bytes.size())
                             : "the file has " + std::to_string(c.has) + " after it") +
                  ")");
    }
    // These fit, and play the whole song: 51200 and 160000 sample frames
    // (see above). An XM may stop where an instrument would start: MOD2XM's
    // files end so.
    for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
             {"stops.xm", xm.substr(0, 379)},
             {"adpcm_whole.xm", adpcm.substr(0, 682 + 48)},
             {"old_whole.xm", old_xm},
             {"packed_fits.it", packed_fits}}) {
        const std::string path = write_music(name, bytes);
        CAPTURE(path);
        CHECK(load_music_file(path).pcm.size() == 2 * (name.ends_with(".it") ? 160000u : 51200u));
    }
    // XM 1.03's order of parts holds the same song.
    CHECK(load_music_file(write_music("old.xm", old_xm)).pcm ==
          load_music_file(write_music("new.xm", xm)).pcm);
}

TEST_CASE("a MOD cut short inside a pattern or its sample's data is refused, naming the part "
          "(libxmp plays it with a shorter sample, or as another format); the channels come from "
          "its tag") {
    // test_mod(): 1084 bytes of header, order list and "M.K." (4 channels),
    // patterns 0 and 1 of 64 rows x 4 channels x 4 bytes, then sample 1's
    // 32 words.
    const std::string mod = test_mod();
    REQUIRE(mod.size() == 1084 + 2 * 1024 + 64);
    const auto tagged = [&](const char* tag) {
        std::string b = mod;
        b.replace(1080, 4, tag);
        return b;
    };
    const auto cut = [](const std::string& part, int at, int needs, int has) {
        return "the MOD module is cut short (" + part + " at byte " + std::to_string(at) +
               " needs " + std::to_string(needs) + " bytes, the file has " + std::to_string(has) +
               " after it)";
    };
    const auto refusal_of = [](const std::string& bytes) {
        try {
            check_module_layout(bytes);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    CHECK(refusal_of(mod) == "accepted");
    CHECK(refusal_of(mod + "trailing bytes") == "accepted");
    CHECK(refusal_of(mod.substr(0, 3132 + 30)) == cut("sample 1's data", 3132, 64, 30));
    CHECK(refusal_of(mod.substr(0, 3132)) == cut("sample 1's data", 3132, 64, 0));
    CHECK(refusal_of(mod.substr(0, 2108 + 100)) == cut("pattern 2", 2108, 1024, 100));
    // 6 channels (FastTracker's tag): patterns of 1536 bytes; 12 ("12CH"): 3072.
    CHECK(refusal_of(tagged("6CHN")) == cut("pattern 2", 2620, 1536, 576));
    CHECK(refusal_of(tagged("12CH")) == cut("pattern 1", 1084, 3072, 2112));
    // Startrekker's 4-channel tag (another libxmp loader, the same layout).
    CHECK(refusal_of(tagged("FLT4").substr(0, 3150)) == cut("sample 1's data", 3132, 64, 18));
    // Digital Tracker's tags: 4 bytes of its own after the tag, then the patterns.
    CHECK(refusal_of(tagged("FA08")) == cut("pattern 2", 3136, 2048, 60));
    CHECK(refusal_of(tagged("FA04")) == cut("sample 1's data", 3136, 64, 60));
    // A finetune byte past its nibble: libxmp still reads the file as a MOD.
    std::string fine = mod.substr(0, 3132 + 30);
    fine[20 + 24] = 0x20;
    CHECK(refusal_of(fine) == cut("sample 1's data", 3132, 64, 30));
    // Not a MOD as libxmp's Protracker loader reads it: other loaders decide.
    // A UNIC Tracker module of the same tag (768-byte patterns, this exact
    // size); a sample volume over 64; no tag libxmp knows.
    CHECK(refusal_of(mod.substr(0, 1084 + 2 * 768 + 64)) == "accepted");
    // ... only with "M.K." (libxmp tells a UNIC by that tag and size).
    CHECK(refusal_of(tagged("8CHN").substr(0, 1084 + 2 * 768 + 64)) ==
          cut("pattern 1", 1084, 2048, 1600));
    std::string loud = mod.substr(0, 3132 + 30);
    loud[20 + 30 * 2 + 25] = 65;
    CHECK(refusal_of(loud) == "accepted");
    CHECK(refusal_of(tagged("0CHN").substr(0, 2000)) == "accepted");
    CHECK(refusal_of(tagged("33CH").substr(0, 2000)) == "accepted");
    // Cut inside its first pattern libxmp's own test no longer knows the
    // file (it said "not a music file"): the tag makes it a MOD, cut short.
    const std::string early = write_music("early.mod", mod.substr(0, 1500));
    CHECK(refusal(early) == early + ": " + cut("pattern 1", 1084, 1024, 416));
    // And through the loader: the same line, naming the file.
    const std::string path = write_music("sample.mod", mod.substr(0, 3132 + 30));
    CHECK(refusal(path) == path + ": " + cut("sample 1's data", 3132, 64, 30));
}

TEST_CASE("docs/music.md's timeline for a module at speed 6, 125 bpm: rows_per_beat=4 bpm=125 puts "
          "row r on the module's row r") {
    const MusicFile music = load_music_file(write_music("timeline.mod", test_mod()));
    const auto sound = make_music_soundtrack(std::make_shared<MusicFile>(music));
    const Timeline tl{50, {125, 1}, {4, 1}};
    for (std::int64_t r = 1; r < 64; ++r) {
        CAPTURE(r);
        const auto f = static_cast<Frame>(row_to_frame(tl, r));
        REQUIRE(f == 6 * r);
        REQUIRE(sound->position(f).row == r);
        REQUIRE(sound->position(f - 1).row == r - 1);
        REQUIRE(frame_to_row(tl, f) == r);
    }
}

TEST_CASE("load_music reads a path once: a file changed or broken after it was checked plays as it "
          "was read") {
    const std::string path = write_music("again.wav", wav16(1, 48000, {1, 2, 3}));
    const auto a = load_music(path), b = load_music(path);
    CHECK(a.get() == b.get());
    write_text(path, "no longer music");
    const auto c = load_music(path);
    CHECK(c.get() == a.get());
    REQUIRE(c->pcm.size() == 6);
    CHECK(c->pcm[0] == 1);
    const std::string other = write_music("other.wav", wav16(1, 48000, {4, 5, 6, 7}));
    CHECK(load_music(other)->pcm.size() == 8); // another path is read
}
