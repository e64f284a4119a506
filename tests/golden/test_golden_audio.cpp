// Golden audio: a few seconds of the demo's soundtrack in every scene, and a
// --music Ogg Vorbis file as knot plays it (stb_vorbis decodes in floating
// point, compiled with knot's flags, then resampled to 48000 Hz), hashed
// (FNV-1a 64 of the 16-bit samples) and compared with tests/golden/audio.txt,
// in every compiler configuration CI builds the goldens with.
// A mismatch writes the rendered WAV into the failure folder; with
// KNOT_UPDATE_GOLDENS=1 the hashes are rewritten instead.
#include "effects/demo.hpp"
#include "effects/demo_music.hpp"
#include "engine/atomic_file.hpp"
#include "engine/wav.hpp"
#include "splines/track_file.hpp"
#include "tools/music_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::uint64_t fnv1a(const std::vector<std::int16_t>& pcm) {
    std::uint64_t h = 14695981039346656037ull;
    for (std::int16_t s : pcm)
        for (int b = 0; b < 2; ++b) {
            h ^= static_cast<std::uint16_t>(s) >> (8 * b) & 0xFFu;
            h *= 1099511628211ull;
        }
    return h;
}

std::string hex(std::uint64_t v) {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

} // namespace

TEST_CASE("golden audio: three seconds of every scene, spline and linear, and an Ogg file") {
    const knot::ParsedTracks parsed =
        knot::parse_track_file(knot::default_tracks_text(), knot::kDefaultTracksName);
    REQUIRE(parsed.ok());
    const knot::DemoPtr demo = knot::make_demo(parsed.set);
    const std::string golden = std::string(KNOT_GOLDEN_DIR) + "/audio.txt";
    std::map<std::string, std::string> want;
    {
        std::ifstream in(golden);
        std::string name, value;
        while (in >> name >> value)
            want[name] = value;
    }
    const bool update = std::getenv("KNOT_UPDATE_GOLDENS") != nullptr;
    std::ostringstream text;
    text << "# FNV-1a 64 of the soundtrack's samples (tests/golden/test_golden_audio.cpp)\n";
    const auto check = [&](const std::string& name, const std::vector<std::int16_t>& pcm) {
        const std::string got = hex(fnv1a(pcm));
        text << name << " " << got << "\n";
        if (update) return;
        CAPTURE(name);
        if (want[name] != got) {
            const std::string dir = KNOT_GOLDEN_FAILURES_DIR;
            std::filesystem::create_directories(dir);
            knot::write_file_atomic(dir + "/" + name + ".wav",
                                    knot::encode_wav(pcm, knot::synth::kSampleRate));
            FAIL_CHECK("audio " << name << " hashes " << got << ", the golden is '" << want[name]
                                << "'; the WAV is in " << dir << "/" << name << ".wav");
        }
    };
    for (auto mode : {knot::EvalMode::spline, knot::EvalMode::linear}) {
        knot::synth::Renderer music = knot::make_demo_music(*demo, mode);
        for (const knot::SceneInfo& s : knot::demo_scenes()) {
            // 150 frames (3 s) from a fifth into the scene: between keys.
            const knot::Frame from = s.first + (s.last - s.first) / 5;
            std::vector<std::int16_t> pcm(150 * knot::synth::kFrameValues);
            for (int i = 0; i < 150; ++i)
                music.render_frame(from + i, pcm.data() + i * knot::synth::kFrameValues);
            const std::string name = s.name + "_" + std::to_string(from) +
                                     (mode == knot::EvalMode::spline ? "_spline" : "_linear");
            check(name, pcm);
        }
    }
    // The demo's sound at frames 800-924 (2.5 s), encoded by ffmpeg's
    // libvorbis at 44100 Hz, quality 2. Besides its hash: it must be that
    // sound, as near as a lossy codec and two resamplings leave it (ffmpeg's
    // own decoder and resampler give 15.5 dB), and not shifted in time.
    const std::vector<std::int16_t> ogg =
        knot::cli::load_music_file(std::string(KNOT_GOLDEN_DIR) + "/music_excerpt.ogg").pcm;
    check("ogg_music_excerpt", ogg);
    {
        knot::synth::Renderer music = knot::make_demo_music(*demo, knot::EvalMode::spline);
        std::vector<std::int16_t> source(125 * knot::synth::kFrameValues);
        for (int i = 0; i < 125; ++i)
            music.render_frame(800 + i, source.data() + i * knot::synth::kFrameValues);
        REQUIRE(ogg.size() >= source.size());
        // Signal-to-noise ratio in dB with the Ogg moved by `shift` values
        // (whole stereo frames: even), past a margin at both ends.
        const auto snr = [&](std::ptrdiff_t shift) {
            double signal = 0, noise = 0;
            for (std::size_t i = 2000; i + 2000 < source.size(); ++i) {
                const double s = source[i];
                const double e =
                    s - ogg[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + shift)];
                signal += s * s;
                noise += e * e;
            }
            return 10 * std::log10(signal / noise);
        };
        const double aligned = snr(0);
        CHECK(aligned > 12.0);
        for (std::ptrdiff_t shift : {-4, -2, 2, 4})
            CHECK(snr(shift) < aligned);
    }
    if (update) {
        const std::string t = text.str();
        std::ifstream in(golden);
        std::stringstream old;
        old << in.rdbuf();
        if (old.str() != t)
            knot::write_file_atomic(golden, std::vector<std::uint8_t>(t.begin(), t.end()));
    }
}
