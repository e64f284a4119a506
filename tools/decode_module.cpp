// Tracker modules (MOD, XM, S3M, IT, and whatever else libxmp reads) played
// once through libxmp at 48000 Hz, recording for every tick where the song
// is (order, row, bpm, speed), so the timeline can follow the module.
#include "tools/music_decoders.hpp"

#include <xmp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace knot::cli {

namespace {

std::string xmp_error(int code) {
    switch (-code) {
    case XMP_ERROR_FORMAT:
        return "a module format libxmp does not know";
    case XMP_ERROR_LOAD:
        return "libxmp cannot load it (a broken or truncated module)";
    case XMP_ERROR_DEPACK:
        return "libxmp cannot unpack it";
    case XMP_ERROR_SYSTEM:
        return "libxmp hit a system error";
    default:
        return "libxmp refuses it (error " + std::to_string(code) + ")";
    }
}

struct Context {
    xmp_context c = xmp_create_context();
    bool loaded = false, playing = false;
    ~Context() {
        if (playing) xmp_end_player(c);
        if (loaded) xmp_release_module(c);
        if (c != nullptr) xmp_free_context(c);
    }
};

} // namespace

bool looks_like_module(const std::string& bytes) {
    xmp_test_info info{};
    return xmp_test_module_from_memory(bytes.data(), static_cast<long>(bytes.size()), &info) == 0 ||
           has_mod_tag(bytes);
}

ModuleMusic decode_module(const std::string& bytes, std::int64_t max_frames) {
    check_module_layout(bytes);
    Context x;
    if (x.c == nullptr) throw std::runtime_error("libxmp cannot start (out of memory)");
    const int loaded =
        xmp_load_module_from_memory(x.c, bytes.data(), static_cast<long>(bytes.size()));
    if (loaded != 0) throw std::runtime_error(xmp_error(loaded));
    x.loaded = true;
    const int started = xmp_start_player(x.c, kMusicRate, 0); // 16-bit signed stereo
    if (started != 0) throw std::runtime_error(xmp_error(started));
    x.playing = true;
    xmp_set_player(x.c, XMP_PLAYER_INTERP,
                   XMP_INTERP_LINEAR); // named, not left to libxmp's default

    ModuleMusic out;
    xmp_module_info mi{};
    xmp_get_module_info(x.c, &mi);
    if (mi.mod != nullptr) {
        out.type = mi.mod->type;
        out.title = mi.mod->name;
    }
    // Room for the song as libxmp's scan of it times it, and 0.1 s (at most
    // max_frames): grown by doubling, ten minutes of output (110 MiB) took
    // up to twice that.
    if (mi.num_sequences > 0 && mi.seq_data != nullptr && mi.seq_data[0].duration > 0)
        out.pcm.reserve(static_cast<std::size_t>(
            2 * std::min<std::int64_t>(max_frames, (std::int64_t{mi.seq_data[0].duration} + 100) *
                                                       (kMusicRate / 1000))));
    xmp_frame_info fi{};
    std::int64_t frames = 0, rows = 0;
    int last_order = -1, last_row = -1;
    while (frames < max_frames && xmp_play_frame(x.c) == 0) {
        xmp_get_frame_info(x.c, &fi);
        if (fi.loop_count > 0) break; // the song is over: it would start again here
        if (fi.pos != last_order || fi.row != last_row || fi.frame == 0) ++rows;
        last_order = fi.pos;
        last_row = fi.row;
        out.ticks.push_back({frames, fi.pos, fi.row, fi.bpm, fi.speed, rows});
        const std::int64_t n = fi.buffer_size / 4; // 2 channels x 16 bits
        const auto* s = static_cast<const std::int16_t*>(fi.buffer);
        out.pcm.insert(out.pcm.end(), s, s + 2 * std::min(n, max_frames - frames));
        frames += n;
    }
    return out;
}

} // namespace knot::cli
