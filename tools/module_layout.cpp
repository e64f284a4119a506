// Whether a MOD, XM, S3M or IT module's own structure fits in its file, checked
// before libxmp sees it. libxmp plays a module cut short as if nothing were
// wrong: a sample cut inside its data plays shorter, one cut off whole (or an
// XM cut inside an instrument header) plays silence. Here every part the
// module's headers place (headers, patterns, instruments, sample data) must
// lie inside the file, as libxmp would read it, or the file is refused.
#include "tools/music_decoders.hpp"

#include <algorithm>
#include <stdexcept>

namespace knot::cli {

namespace {

// The file's bytes, and a refusal naming the part that does not fit.
struct Layout {
    const std::string& b;
    const char* kind; // "XM", "S3M", "IT"

    // Throws unless the n bytes at `at` are all in the file.
    void need(std::uint64_t at, std::uint64_t n, const std::string& what) const {
        const std::uint64_t size = b.size();
        if (at <= size && n <= size - at) return;
        throw std::runtime_error(
            std::string("the ") + kind + " module is cut short (" + what + " at byte " +
            std::to_string(at) + " needs " + std::to_string(n) + " bytes, " +
            (at > size ? "the file ends at byte " + std::to_string(size)
                       : "the file has " + std::to_string(size - at) + " after it") +
            ")");
    }
    // The n-byte little-endian number at `at` (checked by a need() before).
    std::uint64_t le(std::uint64_t at, int n) const {
        return read_le(b, static_cast<std::size_t>(at), n);
    }
};

// libxmp's own limits: a module beyond them it refuses itself, so they
// bound the work here too (an IT sample's compressed blocks are walked one
// by one: at most 255 samples of 2^28 samples, 16384 blocks each).
constexpr std::uint64_t kMaxCount = 255;            // IT, S3M: instruments, samples, patterns
constexpr std::uint64_t kMaxSampleLength = 1 << 28; // libxmp's MAX_SAMPLE_SIZE

std::string nth(const char* what, std::uint64_t i) {
    return std::string(what) + " " + std::to_string(i + 1);
}

// FastTracker 2 XM: header, then patterns (header and packed data) and then
// instruments, each a header, its samples' headers and their data (XM 1.02
// and 1.03: instruments first, then patterns, then all the sample data).
void check_xm(const Layout& f) {
    f.need(0, 80, "the header");
    const std::uint64_t version = f.le(58, 2), header = f.le(60, 4);
    f.need(60, header, "the header");
    const std::uint64_t patterns = f.le(70, 2), instruments = f.le(72, 2);
    std::uint64_t at = 60 + header, later_samples = 0;
    const auto check_patterns = [&] {
        for (std::uint64_t p = 0; p < patterns; ++p) {
            const std::string name = nth("pattern", p);
            f.need(at, version > 0x0102 ? 9 : 8, name + "'s header");
            const std::uint64_t length = f.le(at, 4),
                                data = f.le(at + (version > 0x0102 ? 7 : 6), 2);
            f.need(at, length, name + "'s header");
            f.need(at + length, data, name + "'s data");
            at += length + data;
        }
    };
    const auto check_instruments = [&] {
        for (std::uint64_t i = 0; i < instruments; ++i) {
            // A file may stop where an instrument would start: MOD2XM writes
            // 31 instruments' count whatever it stores, and libxmp plays the
            // instruments that are there.
            if (at == f.b.size()) return;
            const std::string name = nth("instrument", i);
            f.need(at, 29, name + "'s header");
            const std::uint64_t size = f.le(at, 4), samples = f.le(at + 27, 2);
            f.need(at, samples == 0 ? size : std::max<std::uint64_t>(size, 33), name + "'s header");
            // libxmp reads 40 bytes a sample header, whatever size the
            // instrument header gives them.
            const std::uint64_t headers = at + size;
            f.need(headers, 40 * samples, name + "'s sample headers");
            at = headers + 40 * samples;
            for (std::uint64_t s = 0; s < samples; ++s) {
                const std::uint64_t length = f.le(headers + 40 * s, 4);
                if (version <= 0x0103) {
                    later_samples += length;
                    continue;
                }
                // ModPlug's 4-bit ADPCM (byte 17 0xad): a 16-byte table, then
                // two samples a byte.
                const bool adpcm = f.le(headers + 40 * s + 17, 1) == 0xad;
                const std::uint64_t bytes = adpcm ? 16 + (length + 1) / 2 : length;
                f.need(at, bytes, nth("sample", s) + " of " + name);
                at += bytes;
            }
        }
    };
    if (version <= 0x0103) {
        check_instruments();
        check_patterns();
        f.need(at, later_samples, "the sample data");
    } else {
        check_patterns();
        check_instruments();
    }
}

// Scream Tracker 3 S3M: after the order list, 16-byte-unit pointers to the
// instruments (each an 80-byte header pointing at its sample) and patterns
// (each its packed length, these two bytes included, then the data).
void check_s3m(const Layout& f) {
    f.need(0, 96, "the header");
    const std::uint64_t orders = f.le(32, 2), instruments = f.le(34, 2), patterns = f.le(36, 2);
    if (orders > kMaxCount || instruments > kMaxCount || patterns > kMaxCount) return;
    const std::uint64_t table = 96 + orders;
    f.need(96, orders + 2 * (instruments + patterns), "the order list and pointers");
    for (std::uint64_t i = 0; i < instruments; ++i) {
        const std::string name = nth("instrument", i);
        const std::uint64_t at = 16 * f.le(table + 2 * i, 2);
        f.need(at, 80, name + "'s header");
        if (f.le(at, 1) >= 2) continue; // an AdLib instrument: no sample data
        const std::uint64_t length = f.le(at + 16, 4);
        // libxmp reads the data at the low 16 bits of the pointer (byte 13,
        // its high byte, ignored), 2 bytes a sample when 16-bit (flag 4),
        // packing 4 its ADPCM.
        const std::uint64_t data = 16 * f.le(at + 14, 2);
        const bool wide = (f.le(at + 31, 1) & 4) != 0, adpcm = f.le(at + 30, 1) == 4;
        if (length > 0)
            f.need(data, adpcm ? 16 + (length + 1) / 2 : length * (wide ? 2 : 1),
                   name + "'s sample");
    }
    for (std::uint64_t p = 0; p < patterns; ++p) {
        const std::uint64_t at = 16 * f.le(table + 2 * (instruments + p), 2);
        if (at == 0) continue; // an empty pattern
        f.need(at, 2, nth("pattern", p));
        f.need(at, f.le(at, 2), nth("pattern", p));
    }
}

// Impulse Tracker IT: after the order list, byte offsets of the instruments
// (libxmp refuses one cut short itself), the samples (each an 80-byte
// "IMPS" header pointing at its data) and the patterns (8 bytes of header,
// the first the packed length, then the data).
void check_it(const Layout& f) {
    f.need(0, 192, "the header");
    const std::uint64_t orders = f.le(32, 2), instruments = f.le(34, 2), samples = f.le(36, 2),
                        patterns = f.le(38, 2);
    if (instruments > kMaxCount || samples > kMaxCount || patterns > kMaxCount) return;
    const std::uint64_t table = 192 + orders + 4 * instruments;
    f.need(192, orders + 4 * (instruments + samples + patterns), "the order list and pointers");
    for (std::uint64_t s = 0; s < samples; ++s) {
        const std::string name = nth("sample", s);
        const std::uint64_t at = f.le(table + 4 * s, 4);
        f.need(at, 80, name + "'s header");
        if (f.b.compare(at, 4, "IMPS") != 0) continue; // libxmp skips it
        const std::uint64_t flags = f.le(at + 18, 1);
        const std::uint64_t length = f.le(at + 48, 4); // in samples
        std::uint64_t data = f.le(at + 72, 4);
        // No sample data as libxmp reads it, or one it refuses.
        if ((flags & 1) == 0 || length <= 1 || length > kMaxSampleLength) continue;
        const bool wide = (flags & 2) != 0;
        if ((flags & 8) == 0) {
            f.need(data, length * (wide ? 2 : 1), name + "'s data");
            continue;
        }
        // IT 2.14 compressed: blocks of 0x8000 samples (0x4000 16-bit),
        // each its byte count in 2 bytes, then the bits.
        const std::uint64_t block = wide ? 0x4000 : 0x8000;
        const std::string part = name + "'s compressed data";
        for (std::uint64_t left = length; left > 0; left -= std::min(left, block)) {
            f.need(data, 2, part);
            const std::uint64_t bytes = f.le(data, 2);
            f.need(data + 2, bytes, part);
            data += 2 + bytes;
        }
    }
    for (std::uint64_t p = 0; p < patterns; ++p) {
        const std::uint64_t at = f.le(table + 4 * (samples + p), 4);
        if (at == 0) continue; // an empty pattern
        f.need(at, 8, nth("pattern", p));
        f.need(at, 8 + f.le(at, 2), nth("pattern", p));
    }
}

// A 31-sample MOD as libxmp's Protracker loader reads it (and its Startrekker
// loader the 4-channel FLT4 and EXO4, laid out alike), from the tag at byte
// 1080: its channels, and where its patterns start. (FLT8 keeps its 8
// channels as pairs of 4-channel patterns: left to libxmp.)
struct ModTag {
    int channels = 0; // 0: not such a MOD
    std::uint64_t patterns_at = 1084;
    bool mk = false; // "M.K.": it may also be a UNIC Tracker module
};

ModTag mod_tag(const std::string& b) {
    if (b.size() < 1084) return {};
    const std::string tag = b.substr(1080, 4);
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (digit(tag[0]) && digit(tag[1]) && tag.compare(2, 2, "CH") == 0) {
        const int n = (tag[0] - '0') * 10 + (tag[1] - '0');
        return n >= 1 && n <= 32 ? ModTag{n} : ModTag{};
    }
    if (digit(tag[0]) && tag[0] != '0' && tag.compare(1, 3, "CHN") == 0) return {tag[0] - '0'};
    struct Known {
        const char* tag;
        int channels;
        std::uint64_t skip; // Digital Tracker keeps 4 bytes of its own after the tag
    };
    static constexpr Known kTags[] = {
        {"M.K.", 4, 0}, {"M!K!", 4, 0}, {"M&K!", 4, 0}, {"N.T.", 4, 0}, {"6CHN", 6, 0},
        {"8CHN", 8, 0}, {"CD61", 6, 0}, {"CD81", 8, 0}, {"TDZ4", 4, 0}, {"FA04", 4, 4},
        {"FA06", 6, 4}, {"FA08", 8, 4}, {"NSMS", 4, 0}, {"FLT4", 4, 0}, {"EXO4", 4, 0}};
    for (const Known& k : kTags) {
        if (tag != k.tag) continue;
        // libxmp takes these tags only with sample volumes up to 64: other
        // formats put bytes there too.
        for (std::size_t i = 0; i < 31; ++i)
            if (static_cast<unsigned char>(b[20 + 30 * i + 25]) > 64) return {};
        return {k.channels, 1084 + k.skip, tag == "M.K."};
    }
    return {};
}

// Protracker MOD (31 samples): the header, order list and tag, then the
// patterns (64 rows of 4 bytes a channel; as many as the highest order,
// counted up to the first order over 127), then each sample's data in turn
// (its length in 2-byte words in its header).
void check_mod(const Layout& f, const ModTag& tag) {
    std::uint64_t patterns = 0, sample_bytes = 0;
    for (std::size_t i = 0; i < 128; ++i) {
        const auto order = static_cast<unsigned char>(f.b[952 + i]);
        if (order > 0x7f) break;
        patterns = std::max<std::uint64_t>(patterns, order);
    }
    ++patterns;
    for (std::size_t s = 0; s < 31; ++s)
        sample_bytes += 2 * read_be(f.b, 20 + 30 * s + 22, 2);
    // A UNIC Tracker module carries "M.K." with 768-byte patterns; libxmp
    // tells it by this exact size.
    if (tag.mk && f.b.size() == 1084 + patterns * 768 + sample_bytes) return;
    const std::uint64_t pattern_bytes = 64 * 4 * static_cast<std::uint64_t>(tag.channels);
    std::uint64_t at = tag.patterns_at;
    for (std::uint64_t p = 0; p < patterns; ++p, at += pattern_bytes)
        f.need(at, pattern_bytes, nth("pattern", p));
    for (std::size_t s = 0; s < 31; ++s) {
        const std::uint64_t length = 2 * read_be(f.b, 20 + 30 * s + 22, 2);
        f.need(at, length, nth("sample", s) + "'s data");
        at += length;
    }
}

} // namespace

bool has_mod_tag(const std::string& bytes) {
    return mod_tag(bytes).channels > 0;
}

void check_module_layout(const std::string& bytes) {
    // The magic libxmp's loaders test for; other formats are left to libxmp.
    if (bytes.compare(0, 17, "Extended Module: ") == 0) {
        check_xm({bytes, "XM"});
    } else if (bytes.size() >= 48 && bytes.compare(44, 4, "SCRM") == 0 && bytes[29] == 0x10) {
        check_s3m({bytes, "S3M"});
    } else if (bytes.compare(0, 4, "IMPM") == 0) {
        check_it({bytes, "IT"});
    } else if (const ModTag tag = mod_tag(bytes); tag.channels > 0) {
        check_mod({bytes, "MOD"}, tag);
    }
}

} // namespace knot::cli
