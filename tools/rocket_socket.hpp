// The TCP connection to a Rocket editor: the one file of knot that uses
// sockets (tools/rocket_socket.cpp). Non-blocking throughout: connecting,
// reading and writing never hold up a frame.
#pragma once

#include "tools/rocket_client.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace knot::cli {

// What one receive() takes from the socket at most (a frame's worth): an
// editor sending without pause cannot hold a frame up or fill knot's memory;
// the rest waits in the socket, and TCP slows the editor down. RocketEditor
// sends every key it has on connecting, 14 bytes each: 4681 keys a frame.
inline constexpr std::size_t kRocketReceiveMax = 64 * 1024;

// What may wait unsent for the editor (in knot, beyond what the socket's own
// buffers hold) before it is taken for an editor that stopped reading and the
// connection is dropped: knot's rows (5 bytes each time the row changes) must
// not grow its memory for ever. A real editor reads them at once; 1 MiB is
// over an hour of rows at 50 a second.
inline constexpr std::size_t kRocketUnsentMax = 1024 * 1024;
inline constexpr const char* kRocketNotReading =
    "the editor stopped reading: more than 1 MiB waits unsent";

// A transport to address. A host name that is not a numeric address is
// resolved once, here (before the player starts), never during a frame.
// Each address the host resolves to is tried in turn until one answers.
std::unique_ptr<RocketTransport> make_tcp_transport(const RocketAddress& address);
// The same over every address of these hosts, in order (the tests give
// "::1" then "127.0.0.1", as "localhost" resolves on many systems).
std::unique_ptr<RocketTransport> make_tcp_transport(const std::vector<std::string>& hosts,
                                                    std::uint16_t port);

} // namespace knot::cli
