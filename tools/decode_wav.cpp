// WAV music through SDL2's loader, the one place that decodes audio files
// with SDL (SDL_LoadWAV_RW from memory; no SDL_Init needed). SDL gives the
// samples in the file's own format; they are made 16-bit here, in integers
// (floats through one double rounding), never through SDL_AudioCVT, whose
// conversions pass through floats and do not keep 16-bit samples exact.
#include "tools/music_decoders.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#if defined(KNOT_HAVE_SDL_WAV)
#include <SDL.h>
#endif

namespace knot::cli {

bool looks_like_wav(const std::string& bytes) {
    return bytes.size() >= 12 && bytes.compare(0, 4, "RIFF") == 0 &&
           bytes.compare(8, 4, "WAVE") == 0;
}

#if defined(KNOT_HAVE_SDL_WAV)

namespace {

// A chunk's four-character name as it can be printed on one line.
std::string printable(std::string id) {
    for (char& c : id)
        if (c < 32 || c > 126) c = '?';
    return id;
}

// Throws when a chunk up to the data chunk claims more bytes than the file
// holds after it. SDL allocates a chunk's claimed size before it reads (a
// 600-byte file claiming 1.5 GB of data got a 1.5 GB allocation), so a size
// is checked here, against the file's real size, before SDL sees it.
void check_chunks(const std::string& bytes) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t at = 12; // after "RIFF", its size and "WAVE"
    while (at <= bytes.size() && bytes.size() - at >= 8) {
        const std::uint64_t length = static_cast<std::uint64_t>(b[at + 4]) |
                                     static_cast<std::uint64_t>(b[at + 5]) << 8 |
                                     static_cast<std::uint64_t>(b[at + 6]) << 16 |
                                     static_cast<std::uint64_t>(b[at + 7]) << 24;
        const std::size_t left = bytes.size() - at - 8;
        const bool data = bytes.compare(at, 4, "data") == 0;
        if (data && length == 0xffffffff && left != length)
            throw std::runtime_error(
                "the WAV file's data size was never filled in (0xffffffff, "
                "as in a WAV written to a pipe): rewrite it (sox in.wav out.wav)");
        if (length > left)
            throw std::runtime_error("the WAV file is cut short (its '" +
                                     printable(bytes.substr(at, 4)) + "' chunk at byte " +
                                     std::to_string(at) + " claims " + std::to_string(length) +
                                     " bytes, the file has " + std::to_string(left) + " after it)");
        if (data) return;                // SDL reads no further
        at += 8 + length + (length & 1); // chunks are padded to even sizes
    }
}

struct SdlWav {
    Uint8* data = nullptr;
    ~SdlWav() { SDL_FreeWAV(data); }
};

// One sample of SDL's format `format` at p, as 16 bits.
std::int16_t sample16(SDL_AudioFormat format, const Uint8* p) {
    switch (format) {
    case AUDIO_U8:
        return static_cast<std::int16_t>((p[0] - 128) * 256);
    case AUDIO_S8:
        return static_cast<std::int16_t>(static_cast<std::int8_t>(p[0]) * 256);
    case AUDIO_S16LSB:
        return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[0] | p[1] << 8));
    case AUDIO_S16MSB:
        return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[1] | p[0] << 8));
    case AUDIO_S32LSB: // the top 16 bits (24-bit WAVs arrive as these)
        return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[2] | p[3] << 8));
    case AUDIO_F32LSB: {
        std::uint32_t bits =
            static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
            static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
        float f = 0;
        std::memcpy(&f, &bits, sizeof f);
        if (!(f == f)) return 0; // NaN
        const double v = std::floor(static_cast<double>(f) * 32768.0 + 0.5);
        return static_cast<std::int16_t>(v >= 32767.0 ? 32767 : v <= -32768.0 ? -32768 : v);
    }
    default:
        throw std::runtime_error("a WAV sample format knot does not read");
    }
}

} // namespace

DecodedSound decode_wav(const std::string& bytes, std::int64_t max_frames) {
    check_chunks(bytes);
    // A file whose data chunk is cut short is an error, not shorter music.
    SDL_SetHint(SDL_HINT_WAVE_TRUNCATION, "strict");
    SDL_RWops* rw = SDL_RWFromConstMem(bytes.data(), static_cast<int>(bytes.size()));
    if (rw == nullptr) throw std::runtime_error(std::string("cannot read it: ") + SDL_GetError());
    SDL_AudioSpec spec{};
    SdlWav wav;
    Uint32 length = 0;
    if (SDL_LoadWAV_RW(rw, 1, &spec, &wav.data, &length) == nullptr)
        throw std::runtime_error(std::string("not a WAV file knot can read (SDL: ") +
                                 SDL_GetError() + ")");
    if (spec.freq <= 0 || spec.channels == 0)
        throw std::runtime_error("a WAV file without a rate or channels");
    const std::size_t width = SDL_AUDIO_BITSIZE(spec.format) / 8;
    const std::int64_t frames = width == 0 ? 0 : length / width / spec.channels;
    // Converted a piece at a time, so only the 48000 Hz output is held whole.
    Resampler resampler(spec.freq, spec.channels, max_frames);
    resampler.expect(frames);
    std::vector<std::int16_t> piece;
    for (std::int64_t at = 0; at < frames && !resampler.full(); at += 4096) {
        const std::int64_t n = std::min<std::int64_t>(4096, frames - at);
        piece.resize(static_cast<std::size_t>(n * spec.channels));
        const Uint8* from = wav.data + static_cast<std::size_t>(at * spec.channels) * width;
        for (std::size_t i = 0; i < piece.size(); ++i)
            piece[i] = sample16(spec.format, from + i * width);
        resampler.push(piece.data(), n);
    }
    return {spec.freq, spec.channels, resampler.finish()};
}

#else

DecodedSound decode_wav(const std::string&, std::int64_t) {
    throw std::runtime_error(
        "this knot was built without SDL2, which it reads WAV files with (install libsdl2-dev "
        "and build again)");
}

#endif

} // namespace knot::cli
