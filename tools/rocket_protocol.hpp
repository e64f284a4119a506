// The GNU Rocket editor protocol as bytes: what knot (the client) sends, and
// the editor's commands decoded from a byte buffer. Pure: no sockets, no
// clock. Every u32 is big-endian. A command is decoded only once all of its
// bytes are there, so half a command is never applied; bytes that cannot be
// a command (an unknown command byte, a key type above 3, a track index knot
// never asked for, a value that is not a finite number) are an error naming
// what was wrong, after which the connection is to be dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace knot::rocket {

inline constexpr std::string_view kClientGreeting = "hello, synctracker!"; // 19 bytes
inline constexpr std::string_view kServerGreeting = "hello, demo!";        // 12 bytes
inline constexpr std::uint16_t kDefaultPort = 1338;

// Command bytes, as in Rocket. GET_TRACK goes from knot to the editor, SET_ROW
// both ways, the others from the editor to knot.
enum class Command : std::uint8_t {
    set_key = 0,
    delete_key = 1,
    get_track = 2,
    set_row = 3,
    pause = 4,
    save_tracks = 5,
};

// Rocket's key types; the count ends the list.
inline constexpr int kKeyTypeCount = 4; // step, linear, smooth, ramp

// A track name knot asks for is at most this long (knot names are shorter).
inline constexpr std::size_t kMaxNameBytes = 1024;

// ---- knot to the editor ---------------------------------------------------

void append_greeting(std::vector<std::uint8_t>& out);
// GET_TRACK: 2, u32 length, the UTF-8 name without a NUL. Throws
// std::length_error for an empty name or one over kMaxNameBytes.
void append_get_track(std::string_view name, std::vector<std::uint8_t>& out);
// SET_ROW: 3, u32 row.
void append_set_row(std::uint32_t row, std::vector<std::uint8_t>& out);

// ---- the editor to knot ---------------------------------------------------

enum class GreetingStatus { need_more, ok, wrong };
// The first bytes the editor sends must be kServerGreeting.
GreetingStatus check_greeting(std::span<const std::uint8_t> received);

struct EditorCommand {
    Command command = Command::save_tracks;
    std::uint32_t track = 0; // set_key, delete_key: index in GET_TRACK order
    std::uint32_t row = 0;   // set_key, delete_key, set_row
    float value = 0;         // set_key
    std::uint8_t type = 0;   // set_key: 0..3
    bool paused = false;     // pause: the flag byte is not 0
};

struct Decoded {
    enum class Status { need_more, command, garbage } status = Status::need_more;
    EditorCommand command;
    std::size_t size = 0; // bytes the command took (status command)
    std::string error;    // what was wrong (status garbage)
};

// Decodes the first command in `bytes` (after the greeting). track_count is
// the number of GET_TRACK requests sent so far.
Decoded decode_command(std::span<const std::uint8_t> bytes, std::uint32_t track_count);

// The byte size of a command from the editor including its command byte, or
// 0 for a byte that is no such command.
std::size_t command_size(std::uint8_t command);

} // namespace knot::rocket
