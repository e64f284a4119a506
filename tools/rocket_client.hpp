// knot as a GNU Rocket client, without sockets or a window: the connection's
// state (waiting, connecting, greeting, connected), retrying every second,
// the greeting and GET_TRACK requests, and the editor's keys per Rocket track
// as whole commands arrive. The bytes go through a RocketTransport: the real
// socket (tools/rocket_socket.cpp) or a test's fake.
#pragma once

#include "splines/rocket_map.hpp"
#include "tools/rocket_protocol.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace knot::cli {

// A byte stream to the editor. Never blocks.
struct RocketTransport {
    virtual ~RocketTransport() = default;
    enum class State { closed, connecting, open };
    // Starts connecting; false with a reason when that failed at once.
    virtual bool open(std::string& why) = 0;
    // The connection's state now; closed with a reason when connecting failed.
    virtual State poll(std::string& why) = 0;
    // Gives up the address being connected to (it has not answered) and
    // starts on the next one the host resolved to; false, with a reason when
    // there is one, when none is left.
    virtual bool try_next(std::string& why) {
        (void)why;
        return false;
    }
    // Appends the bytes that arrived; false with a reason when the editor
    // closed the connection or it failed.
    virtual bool receive(std::vector<std::uint8_t>& into, std::string& why) = 0;
    // Sends (or queues) the bytes; false with a reason on failure.
    virtual bool send(std::span<const std::uint8_t> bytes, std::string& why) = 0;
    virtual void close() = 0;
};

// [HOST:]PORT, default host 127.0.0.1 (an IPv6 address also as [::1]:1338);
// false with a one-line reason for a bad port or host.
struct RocketAddress {
    std::string host = "127.0.0.1";
    std::uint16_t port = rocket::kDefaultPort;
    std::string text() const {
        return (host.find(':') == std::string::npos ? host : "[" + host + "]") + ":" +
               std::to_string(port);
    }
};
bool parse_rocket_address(const std::string& text, RocketAddress& out, std::string& why);

inline constexpr long long kRocketRetryMs = 1000; // between connection attempts
inline constexpr long long kRocketGreetMs = 5000; // for the editor's greeting

// What one update brought.
struct RocketEvents {
    std::vector<std::size_t> changed;      // Rocket tracks (GET_TRACK order) whose keys changed
    std::optional<std::uint32_t> seek_row; // the editor moved its cursor (the last one)
    std::optional<bool> paused;            // the editor paused or resumed (the last one)
    bool save = false;                     // SAVE_TRACKS
    std::vector<std::string> messages;     // connection news and garbage, one line each
    bool error = false;                    // a message reports a dropped connection
};

class RocketClient {
  public:
    enum class Phase { waiting, connecting, greeting, connected };

    RocketClient(RocketTransport& transport, RocketAddress address, std::vector<std::string> names);

    // Once a frame: (re)connects when due, reads what arrived and applies
    // every whole command. now_ms is any monotonic clock in milliseconds.
    RocketEvents update(long long now_ms);
    // While knot plays: tells the editor the row when it changed.
    void playing_row(std::uint32_t row, long long now_ms, RocketEvents& events);

    Phase phase() const { return phase_; }
    // The editor's keys, one Rocket track per name, in GET_TRACK order.
    const std::vector<RocketTrack>& tracks() const { return tracks_; }
    // The connection in words: "connected", "connecting", "waiting for the
    // editor" or "lost, reconnecting".
    std::string state() const;
    // One line, e.g. "rocket 127.0.0.1:1338: connected".
    std::string status() const;
    const RocketAddress& address() const { return address_; }

  private:
    void drop(const std::string& why, long long now_ms, RocketEvents& ev, bool error);
    bool send(const std::vector<std::uint8_t>& bytes, long long now_ms, RocketEvents& ev);
    void on_open(long long now_ms, RocketEvents& ev);
    void read(long long now_ms, RocketEvents& ev);

    RocketTransport& transport_;
    RocketAddress address_;
    std::vector<RocketTrack> tracks_;
    std::vector<bool> full_told_; // a track's key limit reached, said once a connection
    Phase phase_ = Phase::waiting;
    long long next_attempt_ms_ = 0;
    long long phase_since_ms_ = 0;
    std::vector<std::uint8_t> inbox_;
    std::optional<std::uint32_t> sent_row_;
    bool was_connected_ = false;
    bool told_waiting_ = false;
};

} // namespace knot::cli
