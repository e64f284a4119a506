// The TCP connection to a Rocket editor: the one file of knot that uses
// sockets (tools/rocket_socket.cpp). Non-blocking throughout: connecting,
// reading and writing never hold up a frame.
#pragma once

#include "tools/rocket_client.hpp"

#include <memory>

namespace knot::cli {

// A transport to address. A host name that is not a numeric address is
// resolved once, here (before the player starts), never during a frame.
std::unique_ptr<RocketTransport> make_tcp_transport(const RocketAddress& address);

} // namespace knot::cli
