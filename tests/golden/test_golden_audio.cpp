// Golden audio: a few seconds of the demo's soundtrack in every scene, hashed
// (FNV-1a 64 of the 16-bit samples) and compared with tests/golden/audio.txt.
// A mismatch writes the rendered WAV into the failure folder; with
// KNOT_UPDATE_GOLDENS=1 the hashes are rewritten instead.
#include "effects/demo.hpp"
#include "effects/demo_music.hpp"
#include "engine/atomic_file.hpp"
#include "engine/wav.hpp"
#include "splines/track_file.hpp"

#include <doctest/doctest.h>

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

TEST_CASE("golden audio: three seconds of every scene, spline and linear") {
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
            const std::string got = hex(fnv1a(pcm));
            text << name << " " << got << "\n";
            if (update) continue;
            CAPTURE(name);
            if (want[name] != got) {
                const std::string dir = KNOT_GOLDEN_FAILURES_DIR;
                std::filesystem::create_directories(dir);
                knot::write_file_atomic(dir + "/" + name + ".wav",
                                        knot::encode_wav(pcm, knot::synth::kSampleRate));
                FAIL_CHECK("audio " << name << " hashes " << got << ", the golden is '"
                                    << want[name] << "'; the WAV is in " << dir << "/" << name
                                    << ".wav");
            }
        }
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
