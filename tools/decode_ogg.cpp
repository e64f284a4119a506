// Ogg Vorbis music through stb_vorbis (tools/stb_vorbis.cpp holds its code).
// Before stb_vorbis sees a byte, the Ogg pages are walked here: each must be
// whole and its CRC right, and the last must end the stream, so a cut-off or
// damaged file is one clear error rather than shorter music or a decoder
// reading garbage.
#include "tools/music_decoders.hpp"

#define STB_VORBIS_HEADER_ONLY
#include <stb_vorbis.h>

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

namespace knot::cli {

namespace {

// The rates knot plays, those of real music (8 to 192 kHz). stb_vorbis's
// work grows with the samples decoded, so a small file claiming a rate far
// above them costs as much as hours of real music: a crafted file claiming
// 1 MHz, in tiny packets, took tens of seconds for its ten minutes, where
// ten minutes of real 192 kHz music (ffmpeg's libvorbis) take 3 s of CPU.
constexpr std::uint32_t kMinVorbisRate = 8000;
constexpr std::uint32_t kMaxVorbisRate = 192000;
constexpr int kMaxVorbisChannels = 16; // stb_vorbis's STB_VORBIS_MAX_CHANNELS, as it is built

// Ogg's CRC-32: polynomial 0x04c11db7, not reflected, starting from 0.
std::uint32_t ogg_crc(const unsigned char* p, std::size_t n) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t r = i << 24;
            for (int k = 0; k < 8; ++k)
                r = (r & 0x80000000u) ? (r << 1) ^ 0x04c11db7u : r << 1;
            t[i] = r;
        }
        return t;
    }();
    std::uint32_t crc = 0;
    for (std::size_t i = 0; i < n; ++i)
        crc = (crc << 8) ^ table[((crc >> 24) ^ p[i]) & 0xff];
    return crc;
}

// Throws when the pages do not make one whole stream.
void check_pages(const std::string& bytes) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t size = bytes.size();
    std::size_t at = 0;
    int pages = 0;
    bool ended = false;
    std::uint32_t serial = 0;
    while (at < size) {
        const std::string where =
            " (page " + std::to_string(pages + 1) + ", byte " + std::to_string(at) + ")";
        if (size - at < 27) throw std::runtime_error("the Ogg file is cut short" + where);
        if (bytes.compare(at, 4, "OggS") != 0)
            throw std::runtime_error("not an Ogg page where one should start" + where);
        if (b[at + 4] != 0) throw std::runtime_error("an Ogg page of an unknown version" + where);
        const std::size_t segments = b[at + 26];
        if (size - at < 27 + segments)
            throw std::runtime_error("the Ogg file is cut short" + where);
        std::size_t length = 27 + segments;
        for (std::size_t s = 0; s < segments; ++s)
            length += b[at + 27 + s];
        if (size - at < length) throw std::runtime_error("the Ogg file is cut short" + where);
        const std::uint32_t stored = read_le(bytes, at + 22, 4);
        std::string page = bytes.substr(at, length);
        for (int i = 22; i < 26; ++i)
            page[static_cast<std::size_t>(i)] = 0;
        if (ogg_crc(reinterpret_cast<const unsigned char*>(page.data()), page.size()) != stored)
            throw std::runtime_error("an Ogg page is damaged (its checksum is wrong)" + where);
        // One logical stream: stb_vorbis plays the first of a chain (files
        // joined end to end) and fails on one interleaved with video.
        const std::uint32_t page_serial = read_le(bytes, at + 14, 4);
        if (pages == 0) serial = page_serial;
        // A skeleton's first packet, before any page of another stream.
        if (pages == 0 && bytes.compare(at + 27 + segments, 8, std::string("fishead\0", 8)) == 0)
            throw std::runtime_error("an Ogg skeleton stream, not plain Vorbis (knot plays Ogg "
                                     "files of one Vorbis stream)");
        if (ended || page_serial != serial)
            throw std::runtime_error(
                std::string(ended ? "a chained Ogg file: a second stream follows the first"
                                  : "an Ogg file of several streams (sound and video?)") +
                where + "; knot plays Ogg files of one Vorbis stream");
        ended = (b[at + 5] & 4) != 0;
        at += length;
        ++pages;
    }
    if (!ended)
        throw std::runtime_error(
            "the Ogg file is cut short (its last page does not end the stream)");
}

// The identification header's channels and rate, read before stb_vorbis
// does (it calls a stream of 0 channels or at 0 Hz "not Vorbis"); throws for
// those knot does not play. Anything else is left to stb_vorbis to judge.
void check_identification(const std::string& bytes) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t at = 27 + std::size_t{b[26]}; // the first page's first packet
    if (b[26] == 0 || b[27] < 30 || bytes.compare(at, 7, "\x01vorbis") != 0) return;
    const int channels = b[at + 11];
    const std::uint32_t rate = read_le(bytes, at + 12, 4);
    if (channels == 0) throw std::runtime_error("an Ogg Vorbis file of 0 channels");
    if (channels > kMaxVorbisChannels)
        throw std::runtime_error("an Ogg Vorbis file of " + std::to_string(channels) +
                                 " channels (knot reads at most " +
                                 std::to_string(kMaxVorbisChannels) + ")");
    if (rate < kMinVorbisRate || rate > kMaxVorbisRate)
        throw std::runtime_error("an Ogg Vorbis file at " + std::to_string(rate) +
                                 " Hz (knot plays " + std::to_string(kMinVorbisRate) + " to " +
                                 std::to_string(kMaxVorbisRate) + " Hz)");
}

std::string vorbis_error(int code) {
    switch (code) {
    case VORBIS_outofmem:
        return "out of memory";
    case VORBIS_feature_not_supported:
        return "it uses a Vorbis feature stb_vorbis does not have (floor 0)";
    case VORBIS_too_many_channels:
        return "too many channels";
    case VORBIS_unexpected_eof:
        return "the stream ends early";
    case VORBIS_invalid_first_page:
    case VORBIS_bad_packet_type:
        return "not Vorbis (Opus, FLAC and other codecs in Ogg are not read)";
    case VORBIS_ogg_skeleton_not_supported:
        return "an Ogg skeleton stream, not plain Vorbis";
    // An Ogg file with a video stream beside the sound reads as a broken
    // setup (the video's page comes where the setup's should) or as pages of
    // another stream.
    case VORBIS_invalid_setup:
        return "its setup header is damaged, or another stream (video) is interleaved with it; "
               "knot reads Ogg files of one Vorbis stream";
    case VORBIS_incorrect_stream_serial_number:
        return "another stream (video) is interleaved with it; knot reads Ogg files of one "
               "Vorbis stream";
    case VORBIS_cant_find_last_page:
        return "its last page cannot be found (no sound after its headers, or a last page "
               "without a position)";
    default:
        return "a broken Vorbis stream (stb_vorbis error " + std::to_string(code) + ")";
    }
}

struct Closer {
    void operator()(stb_vorbis* v) const { stb_vorbis_close(v); }
};

// All of stb_vorbis's memory (its setup tables, channel buffers and each
// packet's scratch) comes from one buffer of this size, so a setup header
// cannot make it allocate what its codebooks claim (a 5 KB header of 256
// codebooks asks for 30 MiB; larger claims for gigabytes). Real files need
// under 1 MiB: libvorbis (ffmpeg -c:a libvorbis, sox) at 1 to 16 channels,
// 8 to 192 kHz, quality -1 to 10, needed at most 779 KB (6 channels, 48 kHz,
// quality 10), stb_vorbis_info's setup and temp figures and the smallest
// buffer that decodes agreeing. 16 MiB is 20 times that.
constexpr int kVorbisMemory = 16 << 20;

} // namespace

bool looks_like_ogg(const std::string& bytes) {
    return bytes.compare(0, 4, "OggS") == 0;
}

DecodedSound decode_ogg(const std::string& bytes, std::int64_t max_frames) {
    check_pages(bytes);
    check_identification(bytes);
    int error = 0;
    // Not zeroed: the pages stb_vorbis does not use are never touched.
    const std::unique_ptr<char[]> memory(new char[kVorbisMemory]);
    const stb_vorbis_alloc alloc{memory.get(), kVorbisMemory};
    const std::unique_ptr<stb_vorbis, Closer> v(
        stb_vorbis_open_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                               static_cast<int>(bytes.size()), &error, &alloc));
    if (!v && error == VORBIS_outofmem)
        throw std::runtime_error("its Vorbis setup asks for more than " +
                                 std::to_string(kVorbisMemory >> 20) +
                                 " MiB of memory (real music needs under 1 MiB): a damaged file");
    if (!v)
        throw std::runtime_error("not an Ogg Vorbis file knot can read: " + vorbis_error(error));
    const stb_vorbis_info info = stb_vorbis_get_info(v.get());
    if (info.sample_rate < kMinVorbisRate || info.sample_rate > kMaxVorbisRate ||
        info.channels <= 0)
        throw std::runtime_error(
            "an Ogg Vorbis file with a rate or channel count knot does not play");
    Resampler resampler(static_cast<int>(info.sample_rate), 2, max_frames);
    // Room for the length the last page claims, but no more than 64 frames
    // a byte of the file (music at 8 kbps has 8): a small file claiming
    // hours gets no 110 MiB; a real one longer than that grows.
    resampler.expect(std::min<std::int64_t>(stb_vorbis_stream_length_in_samples(v.get()),
                                            64 * static_cast<std::int64_t>(bytes.size())));
    std::vector<short> chunk(4096 * 2);
    while (!resampler.full()) {
        const int n = stb_vorbis_get_samples_short_interleaved(v.get(), 2, chunk.data(),
                                                               static_cast<int>(chunk.size()));
        if (n <= 0) break;
        resampler.push(chunk.data(), n);
    }
    const int late = stb_vorbis_get_error(v.get());
    if (late != VORBIS__no_error && late != VORBIS_need_more_data)
        throw std::runtime_error("the Ogg Vorbis stream is broken: " + vorbis_error(late));
    return {static_cast<int>(info.sample_rate), info.channels, resampler.finish()};
}

} // namespace knot::cli
