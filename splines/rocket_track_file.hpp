// Rocket's binary .track files, as the Rocket player build reads them: one
// file per Rocket track, named PREFIX_NAME.track, holding an int32 key count
// and per key an int32 row, a float32 value and a uint8 type, little-endian
// and unpadded (9 bytes a key after the 4-byte count).
#pragma once

#include "splines/rocket_map.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

inline constexpr int kMaxRocketTrackKeys = 65536;

// PREFIX_NAME.track with every byte of PREFIX and NAME that is not a letter,
// digit, '.', '_' or '/' written as '-' and two upper-case hex digits.
std::string rocket_track_file_name(std::string_view prefix, std::string_view name);
// The track name of a file PREFIX_NAME.track, false with a reason when it is
// not one (wrong prefix, bad -XX escape). A prefix with folders ("data/sync")
// is matched against as many of the path's last folders as it has, so the
// path export wrote (DIR/data/sync_NAME.track) reads back; NAME itself is
// the file name's, without folders.
bool rocket_track_name_of_file(std::string_view path, std::string_view prefix, std::string& name,
                               std::string& why);

// Whether a relative path stays inside the folder it is relative to: not
// absolute and never above it ("a/../b" stays, "../b" and "a/../../b" do
// not). Export refuses a prefix or name whose .track file would not.
bool stays_inside_folder(std::string_view path);

// The bytes of a .track file. Rows must be 0 .. 2^31 - 1, in increasing order.
std::vector<std::uint8_t> write_rocket_track(const RocketTrack& track);

// Reads the keys of a .track file into track.keys; false with a one-line
// reason for a truncated or oversized file, a count over kMaxRocketTrackKeys,
// rows out of order or negative, a type above 3 or a value that is not finite.
bool read_rocket_track(std::span<const std::uint8_t> bytes, RocketTrack& track, std::string& why);

} // namespace knot
