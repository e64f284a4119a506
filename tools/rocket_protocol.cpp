// The Rocket protocol codec: fixed-size big-endian commands, checked whole
// before anything of them is used.
#include "tools/rocket_protocol.hpp"

#include "splines/byte_order.hpp"

#include <bit>
#include <cmath>
#include <stdexcept>

namespace knot::rocket {

namespace {

Decoded garbage(std::string why) {
    Decoded d;
    d.status = Decoded::Status::garbage;
    d.error = std::move(why);
    return d;
}

} // namespace

void append_greeting(std::vector<std::uint8_t>& out) {
    out.insert(out.end(), kClientGreeting.begin(), kClientGreeting.end());
}

void append_get_track(std::string_view name, std::vector<std::uint8_t>& out) {
    if (name.empty() || name.size() > kMaxNameBytes)
        throw std::length_error("a Rocket track name must be 1 .. " +
                                std::to_string(kMaxNameBytes) + " bytes, not " +
                                std::to_string(name.size()));
    out.push_back(static_cast<std::uint8_t>(Command::get_track));
    append_be(out, static_cast<std::uint32_t>(name.size()));
    out.insert(out.end(), name.begin(), name.end());
}

void append_set_row(std::uint32_t row, std::vector<std::uint8_t>& out) {
    out.push_back(static_cast<std::uint8_t>(Command::set_row));
    append_be(out, row);
}

GreetingStatus check_greeting(std::span<const std::uint8_t> received) {
    const std::size_t n = std::min(received.size(), kServerGreeting.size());
    for (std::size_t i = 0; i < n; ++i)
        if (received[i] != static_cast<std::uint8_t>(kServerGreeting[i]))
            return GreetingStatus::wrong;
    return n == kServerGreeting.size() ? GreetingStatus::ok : GreetingStatus::need_more;
}

std::size_t command_size(std::uint8_t command) {
    switch (command) {
    case static_cast<std::uint8_t>(Command::set_key):
        return 1 + 4 + 4 + 4 + 1;
    case static_cast<std::uint8_t>(Command::delete_key):
        return 1 + 4 + 4;
    case static_cast<std::uint8_t>(Command::set_row):
        return 1 + 4;
    case static_cast<std::uint8_t>(Command::pause):
        return 1 + 1;
    case static_cast<std::uint8_t>(Command::save_tracks):
        return 1;
    default:
        return 0; // get_track only goes to the editor
    }
}

Decoded decode_command(std::span<const std::uint8_t> b, std::uint32_t track_count) {
    if (b.empty()) return {};
    const std::uint8_t byte = b[0];
    const std::size_t size = command_size(byte);
    if (size == 0) return garbage("unknown command byte " + std::to_string(byte));
    if (b.size() < size) return {};
    Decoded d;
    d.status = Decoded::Status::command;
    d.size = size;
    EditorCommand& c = d.command;
    c.command = static_cast<Command>(byte);
    switch (c.command) {
    case Command::set_key:
    case Command::delete_key:
        c.track = read_be(b, 1);
        c.row = read_be(b, 5);
        if (c.track >= track_count)
            return garbage("key for track index " + std::to_string(c.track) + ", but only " +
                           std::to_string(track_count) + " track" +
                           (track_count == 1 ? " was" : "s were") + " asked for");
        if (c.command == Command::set_key) {
            c.value = std::bit_cast<float>(read_be(b, 9));
            c.type = b[13];
            if (c.type >= kKeyTypeCount)
                return garbage("key type " + std::to_string(c.type) + " at row " +
                               std::to_string(c.row) + " (types are 0 .. 3)");
            if (!std::isfinite(c.value))
                return garbage("key value is not a finite number at row " + std::to_string(c.row));
        }
        break;
    case Command::set_row:
        c.row = read_be(b, 1);
        break;
    case Command::pause:
        c.paused = b[1] != 0;
        break;
    default:
        break;
    }
    return d;
}

} // namespace knot::rocket
