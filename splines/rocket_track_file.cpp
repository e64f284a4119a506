// .track files: a fixed little-endian layout, checked in full before a key
// is trusted (the count against the size first).
#include "splines/rocket_track_file.hpp"

#include "splines/byte_order.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace knot {

namespace {

constexpr std::size_t kKeyBytes = 4 + 4 + 1;
constexpr const char* kHex = "0123456789ABCDEF";

bool plain_byte(unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '/';
}

void encode(std::string_view s, std::string& out) {
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (plain_byte(c)) {
            out += ch;
        } else {
            out += '-';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

} // namespace

std::string rocket_track_file_name(std::string_view prefix, std::string_view name) {
    std::string out;
    encode(prefix, out);
    out += '_';
    encode(name, out);
    return out + ".track";
}

bool rocket_track_name_of_file(std::string_view path, std::string_view prefix, std::string& name,
                               std::string& why) {
    std::string head;
    encode(prefix, head);
    head += '_';
    // The path's last components, one more than the prefix has folders.
    std::size_t start = path.size() + 1; // just past a '/' after the path's end
    for (auto n = std::count(head.begin(), head.end(), '/') + 1; n > 0; --n) {
        const std::size_t slash = start < 2 ? std::string_view::npos : path.rfind('/', start - 2);
        if (slash == std::string_view::npos) {
            start = 0;
            break;
        }
        start = slash + 1;
    }
    const std::string_view file = path.substr(start);
    const std::string_view tail = ".track";
    if (file.size() <= head.size() + tail.size() || file.substr(0, head.size()) != head ||
        file.substr(file.size() - tail.size()) != tail) {
        why = "not named " + head + "NAME.track";
        return false;
    }
    const std::string_view enc = file.substr(head.size(), file.size() - head.size() - tail.size());
    name.clear();
    for (std::size_t i = 0; i < enc.size(); ++i) {
        if (enc[i] != '-') {
            name += enc[i];
            continue;
        }
        const int hi = i + 2 < enc.size() ? hex_digit(enc[i + 1]) : -1;
        const int lo = i + 2 < enc.size() ? hex_digit(enc[i + 2]) : -1;
        if (hi < 0 || lo < 0) {
            why = "bad escape in the name at byte " + std::to_string(head.size() + i + 1) +
                  " (expected '-' and two upper-case hex digits)";
            return false;
        }
        name += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return true;
}

std::vector<std::uint8_t> write_rocket_track(const RocketTrack& track) {
    std::vector<std::uint8_t> out;
    out.reserve(4 + track.keys.size() * kKeyBytes);
    append_le(out, static_cast<std::uint32_t>(track.keys.size()));
    for (const RocketKey& k : track.keys) {
        append_le(out, static_cast<std::uint32_t>(k.row));
        append_le(out, std::bit_cast<std::uint32_t>(k.value));
        out.push_back(k.type);
    }
    return out;
}

bool stays_inside_folder(std::string_view path) {
    if (path.empty() || path[0] == '/') return false;
    int depth = 0;
    for (std::size_t start = 0; start <= path.size();) {
        std::size_t end = path.find('/', start);
        if (end == std::string_view::npos) end = path.size();
        const std::string_view part = path.substr(start, end - start);
        if (part == "..") {
            if (--depth < 0) return false;
        } else if (!part.empty() && part != ".") {
            ++depth;
        }
        start = end + 1;
    }
    return true;
}

bool read_rocket_track(std::span<const std::uint8_t> b, RocketTrack& track, std::string& why) {
    track.keys.clear();
    if (b.size() < 4) {
        why = "truncated: " + std::to_string(b.size()) +
              " bytes (expected at least the 4-byte key count)";
        return false;
    }
    const auto count = static_cast<std::int32_t>(read_le(b, 0));
    if (count < 0 || count > kMaxRocketTrackKeys) {
        why = "key count " + std::to_string(count) + " (expected 0 .. " +
              std::to_string(kMaxRocketTrackKeys) + ")";
        return false;
    }
    const std::size_t want = 4 + static_cast<std::size_t>(count) * kKeyBytes;
    if (b.size() != want) {
        why = std::string(b.size() < want ? "truncated" : "oversized") + ": " +
              std::to_string(b.size()) + " bytes for " + std::to_string(count) +
              " keys (expected " + std::to_string(want) + ")";
        return false;
    }
    for (std::int32_t i = 0; i < count; ++i) {
        const std::size_t at = 4 + static_cast<std::size_t>(i) * kKeyBytes;
        RocketKey k;
        k.row = static_cast<std::int32_t>(read_le(b, at));
        k.value = std::bit_cast<float>(read_le(b, at + 4));
        k.type = b[at + 8];
        const std::string where = "key " + std::to_string(i) + " (byte " + std::to_string(at) + ")";
        if (k.row < 0 || (!track.keys.empty() && k.row <= track.keys.back().row)) {
            why = where + ": row " + std::to_string(k.row) + " out of order (expected " +
                  (track.keys.empty() ? std::string("a row >= 0")
                                      : "a row after " + std::to_string(track.keys.back().row)) +
                  ")";
            track.keys.clear();
            return false;
        }
        if (k.type >= kRocketTypeCount) {
            why = where + ": key type " + std::to_string(k.type) + " (expected 0 .. 3)";
            track.keys.clear();
            return false;
        }
        if (!std::isfinite(k.value)) {
            why = where + ": value is not a finite number";
            track.keys.clear();
            return false;
        }
        track.keys.push_back(k);
    }
    return true;
}

} // namespace knot
