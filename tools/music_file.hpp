// A music file (--music) decoded whole at load into the soundtrack's form:
// 48000 Hz 16-bit stereo, and for a module where the song is at each video
// frame. A frame's sound is then a copy, and seeking costs nothing.
#pragma once

#include "tools/soundtrack.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace knot::cli {

// The file limits: what is read, and how much music is kept (longer music is
// cut there, and describe() says so).
inline constexpr long long kMaxMusicFileBytes = 128LL << 20;
inline constexpr std::int64_t kMaxMusicSeconds = 10 * 60;

struct MusicFile {
    std::string path;
    std::string summary;           // "song.xm: XM module 'title', 3:12"
    std::vector<std::int16_t> pcm; // 48000 Hz interleaved stereo
    // A module's position at each video frame; empty for WAV and Ogg, which
    // have none.
    std::vector<MusicPosition> frames;
    bool cut = false; // longer than kMaxMusicSeconds
};

// Reads and decodes path, telling the format from its first bytes (not its
// name). Throws std::runtime_error("PATH: what is wrong"), one line, for a
// file that cannot be read, is empty, is of an unknown format or does not decode.
MusicFile load_music_file(const std::string& path);

// load_music_file's decoding of the file's bytes, read already (the fuzzer
// calls it with shorter max_seconds, to try more inputs a second).
MusicFile decode_music(const std::string& path, const std::string& bytes,
                       std::int64_t max_seconds = kMaxMusicSeconds);

// load_music_file, remembered: the same path a second time is not read
// again. The command checks the file before the player opens its window (or
// render writes anything), then makes its soundtrack from the same decoding,
// so a file changed or broken in between cannot fail the run halfway.
std::shared_ptr<const MusicFile> load_music(const std::string& path);

// The file as a Soundtrack: frame k is the 960 sample frames from k * 960,
// silence past the end.
std::unique_ptr<Soundtrack> make_music_soundtrack(std::shared_ptr<const MusicFile> music);

} // namespace knot::cli
