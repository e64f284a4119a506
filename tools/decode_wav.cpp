// WAV music through SDL2's loader, the one place that decodes audio files
// with SDL (SDL_LoadWAV_RW from memory; no SDL_Init needed). SDL gives the
// samples in the file's own format; they are made 16-bit here, in integers
// (floats through one double rounding), never through SDL_AudioCVT, whose
// conversions pass through floats and do not keep 16-bit samples exact.
#include "tools/music_decoders.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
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

// Where the first 'fmt ' chunk and the data chunk are (as SDL finds them:
// the first of each, fmt before data); found is false when there is no such
// pair, and then SDL is left to say what is wrong with the file.
struct WavLayout {
    bool found = false;
    std::size_t fmt_at = 0, fmt_size = 0;   // the chunk's contents
    std::size_t data_at = 0, data_size = 0; // likewise
};

// Throws when a chunk up to the data chunk claims more bytes than the file
// holds after it. SDL allocates a chunk's claimed size before it reads (a
// 600-byte file claiming 1.5 GB of data got a 1.5 GB allocation), so a size
// is checked here, against the file's real size, before SDL sees it.
WavLayout check_chunks(const std::string& bytes) {
    WavLayout layout;
    bool fmt = false;
    std::size_t at = 12; // after "RIFF", its size and "WAVE"
    while (at <= bytes.size() && bytes.size() - at >= 8) {
        const std::uint64_t length = read_le(bytes, at + 4, 4);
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
        if (!fmt && bytes.compare(at, 4, "fmt ") == 0) {
            fmt = true;
            layout.fmt_at = at + 8;
            layout.fmt_size = static_cast<std::size_t>(length);
        }
        if (data) { // SDL reads no further
            layout.found = fmt;
            layout.data_at = at + 8;
            layout.data_size = static_cast<std::size_t>(length);
            return layout;
        }
        at += 8 + length + (length & 1); // chunks are padded to even sizes
    }
    return layout;
}

// A WAV file of the file's fmt chunk and n bytes of its data from `from`:
// SDL decodes the data a piece at a time. SDL reads at most 1046 bytes of a
// fmt chunk (MS ADPCM's coefficients), so no more are copied.
std::string wav_piece(const std::string& bytes, const WavLayout& w, std::size_t from,
                      std::size_t n) {
    const std::size_t fmt = std::min<std::size_t>(w.fmt_size, 1046);
    const auto put = [](std::string& out, std::size_t v) {
        for (int i = 0; i < 4; ++i)
            out += static_cast<char>((v >> (8 * i)) & 0xff);
    };
    std::string out = "RIFF";
    put(out, 4 + 8 + fmt + (fmt & 1) + 8 + n);
    out += "WAVEfmt ";
    put(out, fmt);
    out.append(bytes, w.fmt_at, fmt);
    if (fmt & 1) out += '\0';
    out += "data";
    put(out, n);
    out.append(bytes, w.data_at + from, n);
    return out;
}

// What SDL made of one WAV file in memory: samples in the file's own format.
struct SdlWav {
    SDL_AudioSpec spec{};
    Uint8* data = nullptr;
    Uint32 length = 0;
    SdlWav() = default;
    SdlWav(const SdlWav&) = delete;
    SdlWav& operator=(const SdlWav&) = delete;
    ~SdlWav() { SDL_FreeWAV(data); }
    std::int64_t frames() const {
        const std::size_t width = SDL_AUDIO_BITSIZE(spec.format) / 8;
        return width == 0 || spec.channels == 0 ? 0 : length / width / spec.channels;
    }
};

void sdl_load(const std::string& wav, SdlWav& out) {
    SDL_RWops* rw = SDL_RWFromConstMem(wav.data(), static_cast<int>(wav.size()));
    if (rw == nullptr) throw std::runtime_error(std::string("cannot read it: ") + SDL_GetError());
    if (SDL_LoadWAV_RW(rw, 1, &out.spec, &out.data, &out.length) == nullptr)
        throw std::runtime_error(std::string("not a WAV file knot can read (SDL: ") +
                                 SDL_GetError() + ")");
    if (out.spec.freq <= 0 || out.spec.channels == 0)
        throw std::runtime_error("a WAV file without a rate or channels");
}

// One sample of SDL's format `format` at p, as 16 bits.
std::int16_t sample16(SDL_AudioFormat format, const Uint8* p) {
    switch (format) {
    case AUDIO_U8:
        return static_cast<std::int16_t>((p[0] - 128) * 256);
    case AUDIO_S8:
        return static_cast<std::int16_t>(static_cast<std::int8_t>(p[0]) * 256);
    case AUDIO_S16LSB:
        return static_cast<std::int16_t>(read_le(p, 0, 2));
    case AUDIO_S16MSB:
        return static_cast<std::int16_t>(read_be(p, 0, 2));
    case AUDIO_S32LSB: // the top 16 bits (24-bit WAVs arrive as these)
        return static_cast<std::int16_t>(read_le(p, 2, 2));
    case AUDIO_F32LSB: {
        const std::uint32_t bits = read_le(p, 0);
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

// SDL's samples made 16-bit and resampled, 4096 frames at a time.
void push_samples(const SdlWav& wav, Resampler& resampler) {
    const SDL_AudioSpec& spec = wav.spec;
    const std::size_t width = SDL_AUDIO_BITSIZE(spec.format) / 8;
    const std::int64_t frames = wav.frames();
    std::vector<std::int16_t> piece;
    for (std::int64_t at = 0; at < frames && !resampler.full(); at += 4096) {
        const std::int64_t n = std::min<std::int64_t>(4096, frames - at);
        piece.resize(static_cast<std::size_t>(n * spec.channels));
        const Uint8* from = wav.data + static_cast<std::size_t>(at * spec.channels) * width;
        for (std::size_t i = 0; i < piece.size(); ++i)
            piece[i] = sample16(spec.format, from + i * width);
        resampler.push(piece.data(), n);
    }
}

// Bytes of the file's data SDL decodes at once (whole blocks of it): SDL
// keeps its own decoded copy, 4 times as large for ADPCM, so a whole 128 MiB
// ADPCM file took 512 MiB more.
constexpr std::size_t kPieceBytes = 256 << 10;

} // namespace

DecodedSound decode_wav(const std::string& bytes, std::int64_t max_frames) {
    const WavLayout w = check_chunks(bytes);
    // A file whose data chunk is cut short is an error, not shorter music;
    // the fact chunk's length is ignored (as by most players). Pinned over
    // SDL's environment variables, so the same file decodes the same anywhere.
    SDL_SetHintWithPriority(SDL_HINT_WAVE_TRUNCATION, "strict", SDL_HINT_OVERRIDE);
    SDL_SetHintWithPriority(SDL_HINT_WAVE_FACT_CHUNK, "ignore", SDL_HINT_OVERRIDE);
    const std::size_t align = w.found && w.fmt_size >= 14 ? read_le(bytes, w.fmt_at + 12, 2) : 0;
    if (align == 0) { // SDL says what is wrong (or reads it whole)
        SdlWav wav;
        sdl_load(bytes, wav);
        Resampler resampler(wav.spec.freq, wav.spec.channels, max_frames);
        resampler.expect(wav.frames());
        push_samples(wav, resampler);
        return {wav.spec.freq, wav.spec.channels, resampler.finish()};
    }
    // Whole blocks at a time (ADPCM decodes each block from its own header),
    // so the pieces' samples are the whole file's. A partial last block is
    // tried first: SDL refuses it (strict), before any work on the rest.
    const std::size_t per = std::max<std::size_t>(1, kPieceBytes / align) * align;
    const std::size_t tail = w.data_size % align;
    if (tail != 0) {
        SdlWav probe;
        sdl_load(wav_piece(bytes, w, w.data_size - tail, tail), probe);
    }
    std::unique_ptr<Resampler> resampler;
    DecodedSound out;
    std::size_t at = 0;
    do {
        const std::size_t n = std::min(per, w.data_size - at);
        SdlWav wav;
        sdl_load(wav_piece(bytes, w, at, n), wav);
        if (!resampler) {
            out.rate = wav.spec.freq;
            out.channels = wav.spec.channels;
            resampler = std::make_unique<Resampler>(out.rate, out.channels, max_frames);
            const std::int64_t pieces = static_cast<std::int64_t>((w.data_size + per - 1) / per);
            resampler->expect(wav.frames() * std::max<std::int64_t>(pieces, 1));
        }
        push_samples(wav, *resampler);
        at += n;
    } while (at < w.data_size && !resampler->full());
    out.pcm = resampler->finish();
    return out;
}

#else

DecodedSound decode_wav(const std::string&, std::int64_t) {
    throw std::runtime_error(
        "this knot was built without SDL2, which it reads WAV files with (install libsdl2-dev "
        "and build again)");
}

#endif

} // namespace knot::cli
