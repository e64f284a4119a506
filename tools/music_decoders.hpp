// The decoders behind --music, one file each at the edge of knot: WAV through
// SDL2 (decode_wav.cpp), Ogg Vorbis through stb_vorbis (decode_ogg.cpp),
// tracker modules through libxmp (decode_module.cpp; module_layout.cpp
// checks them first). Each takes the whole file in memory and throws
// std::runtime_error with a phrase saying what is wrong (the caller puts the
// file's name in front).
#pragma once

#include "splines/byte_order.hpp"
#include "tools/pcm.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace knot::cli {

// A WAV or Ogg file decoded and resampled (tools/pcm.hpp's Resampler, as it
// is decoded) to at most max_frames of 48000 Hz stereo; rate and channels
// are the file's own.
struct DecodedSound {
    int rate = 0;
    int channels = 0;
    std::vector<std::int16_t> pcm; // 48000 Hz interleaved stereo
};

// "RIFF....WAVE": any WAV SDL reads (PCM 8/16/24/32-bit, float, ADPCM, A-law,
// mu-law). A header that does not hold together, or data cut short, is an
// error.
bool looks_like_wav(const std::string& bytes);
DecodedSound decode_wav(const std::string& bytes, std::int64_t max_frames);

// "OggS": the pages must be whole, their checksums right and the last one the
// end of the stream (so a truncated file is an error, not shorter music);
// then Vorbis decoded to 16-bit stereo.
bool looks_like_ogg(const std::string& bytes);
DecodedSound decode_ogg(const std::string& bytes, std::int64_t max_frames);

// A module libxmp recognises (MOD, XM, S3M, IT and the others it knows).
bool looks_like_module(const std::string& bytes);

// Throws "the XM module is cut short (...)" when a part a MOD, XM, S3M or IT
// module's headers place (a pattern, an instrument, a sample's data) does
// not lie inside the file: libxmp would play it silent or shorter
// (tools/module_layout.cpp). Other formats pass.
void check_module_layout(const std::string& bytes);

// Whether bytes carry a MOD's tag at byte 1080 (as check_module_layout reads
// it): a module even when libxmp's own test fails on it (a MOD cut inside a
// pattern), so that it is told cut short, not "not a music file".
bool has_mod_tag(const std::string& bytes);

// One tick of a module: where it starts and where the song is.
struct ModuleTick {
    std::int64_t sample = 0; // first sample frame at 48000 Hz
    int order = 0;           // position in the order list
    int row = 0;             // row in the pattern
    int bpm = 0;
    int speed = 0;         // ticks a row
    std::int64_t rows = 0; // rows begun since the start of the song, this one included
};

struct ModuleMusic {
    std::string type;              // libxmp's name of the format, e.g. "Protracker (M.K.)"
    std::string title;             // the module's own, possibly empty
    std::vector<std::int16_t> pcm; // 48000 Hz interleaved stereo
    std::vector<ModuleTick> ticks; // in order, the first at sample 0
};

// Played once from the start to the end of the song (libxmp stops where the
// song would loop), at most max_frames sample frames.
ModuleMusic decode_module(const std::string& bytes, std::int64_t max_frames);

} // namespace knot::cli
