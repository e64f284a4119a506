// The Rocket client's state machine. A connection is dropped (and retried a
// second later) on garbage, on loss and on a missing greeting; the editor's
// keys are kept across a loss and replaced when it sends them again.
#include "tools/rocket_client.hpp"

#include "splines/track.hpp"

#include <algorithm>
#include <charconv>

namespace knot::cli {

namespace {

// A value of the user's in a message: at most 40 characters of it.
std::string clipped(const std::string& s) {
    return s.substr(0, 40) + (s.size() > 40 ? "..." : "");
}

} // namespace

bool parse_rocket_address(const std::string& text, RocketAddress& out, std::string& why) {
    // Checked first, so the messages below can quote the text on one line.
    for (const char c : text)
        if (c <= ' ' || c > '~') {
            why = "the address has a space or a control character (expected [HOST:]PORT)";
            return false;
        }
    RocketAddress a;
    std::string port = text;
    bool bracketed = false;
    if (text.starts_with('[')) { // [IPv6]:PORT, the usual way to write one with a port
        bracketed = true;
        const std::size_t close = text.find(']');
        if (close == std::string::npos || text.compare(close + 1, 1, ":") != 0) {
            why = "'" + text + "' has no ]:PORT after an address in brackets (e.g. [::1]:1338)";
            return false;
        }
        a.host = text.substr(1, close - 1);
        port = text.substr(close + 2);
    } else if (const std::size_t colon = text.rfind(':'); colon != std::string::npos) {
        a.host = text.substr(0, colon);
        port = text.substr(colon + 1);
    }
    if (port != text) {
        if (a.host.empty()) {
            why = "'" + text + "' has no host before ':' (expected [HOST:]PORT)";
            return false;
        }
        // An IPv6 address (and its %zone) only in brackets: "::1" or
        // "fe80::1:1338" alone cannot say where the port starts.
        if (!bracketed && a.host.find_first_of(":%") != std::string::npos) {
            why = "'" + clipped(text) +
                  "' is not HOST:PORT (an IPv6 address goes in brackets: [::1]:1338)";
            return false;
        }
        if (bracketed && a.host.find(':') == std::string::npos) {
            why = "'" + clipped(text) +
                  "': brackets are for IPv6 addresses ([::1]:1338); a name or IPv4 address goes "
                  "without them (localhost:1338)";
            return false;
        }
        // A DNS name is at most 253 characters; the resolver would only fail later.
        if (a.host.size() > 253 ||
            a.host.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                     "0123456789-._:%") != std::string::npos) {
            why = "host '" + clipped(a.host) +
                  "' is not a host name or address (letters, digits, '-', '.', at most 253 "
                  "characters; IPv6 as [::1]:1338)";
            return false;
        }
    }
    unsigned v = 0;
    const auto r = std::from_chars(port.data(), port.data() + port.size(), v);
    if (port.empty() || r.ec != std::errc{} || r.ptr != port.data() + port.size() || v < 1 ||
        v > 65535) {
        why = "port '" + clipped(port) + "' is not 1 .. 65535 (expected [HOST:]PORT, e.g. 1338)";
        return false;
    }
    a.port = static_cast<std::uint16_t>(v);
    out = a;
    return true;
}

RocketClient::RocketClient(RocketTransport& transport, RocketAddress address,
                           std::vector<std::string> names)
    : transport_(transport), address_(std::move(address)) {
    for (std::string& n : names)
        tracks_.push_back({std::move(n), {}, {}});
}

std::string RocketClient::state() const {
    switch (phase_) {
    case Phase::connected:
        return "connected";
    case Phase::connecting:
    case Phase::greeting:
        return "connecting";
    default:
        return was_connected_ ? "lost, reconnecting" : "waiting for the editor";
    }
}

std::string RocketClient::status() const {
    return "rocket " + address_.text() + ": " + state();
}

void RocketClient::drop(const std::string& why, long long now_ms, RocketEvents& ev, bool error) {
    transport_.close();
    const bool was = phase_ == Phase::connected;
    phase_ = Phase::waiting;
    next_attempt_ms_ = now_ms + kRocketRetryMs;
    inbox_.clear();
    sent_row_.reset();
    if (error || was) {
        ev.messages.push_back("rocket: " + why + "; keeping the last keys, retrying every second");
        ev.error = ev.error || error;
        told_waiting_ = true;
    } else if (!told_waiting_) {
        ev.messages.push_back("rocket: no editor at " + address_.text() + " (" + why +
                              "); playing the file's tracks, retrying every second");
        told_waiting_ = true;
    }
}

bool RocketClient::send(const std::vector<std::uint8_t>& bytes, long long now_ms,
                        RocketEvents& ev) {
    std::string why;
    if (transport_.send(bytes, why)) return true;
    drop("connection to " + address_.text() + " lost (" + why + ")", now_ms, ev, false);
    return false;
}

void RocketClient::on_open(long long now_ms, RocketEvents& ev) {
    std::vector<std::uint8_t> hello;
    rocket::append_greeting(hello);
    if (!send(hello, now_ms, ev)) return;
    phase_ = Phase::greeting;
    phase_since_ms_ = now_ms;
}

RocketEvents RocketClient::update(long long now_ms) {
    RocketEvents ev;
    std::string why;
    if (phase_ == Phase::waiting && now_ms >= next_attempt_ms_) {
        if (transport_.open(why)) {
            phase_ = Phase::connecting;
            phase_since_ms_ = now_ms;
        } else {
            drop(why, now_ms, ev, false);
        }
    }
    if (phase_ == Phase::connecting) {
        switch (transport_.poll(why)) {
        case RocketTransport::State::open:
            on_open(now_ms, ev);
            break;
        case RocketTransport::State::closed:
            drop(why, now_ms, ev, false);
            break;
        default:
            // An address that drops the connection silently (a firewall, a
            // full backlog) must not keep knot from the host's other ones.
            if (now_ms - phase_since_ms_ >= kRocketRetryMs) {
                std::string next_why;
                if (transport_.try_next(next_why))
                    phase_since_ms_ = now_ms;
                else
                    drop(next_why.empty() ? "no answer within a second" : next_why, now_ms, ev,
                         false);
            }
            break;
        }
    }
    if (phase_ == Phase::greeting || phase_ == Phase::connected) read(now_ms, ev);
    if (phase_ == Phase::greeting && now_ms - phase_since_ms_ >= kRocketGreetMs)
        drop("the editor at " + address_.text() + " did not greet within 5 seconds; dropped",
             now_ms, ev, true);
    std::sort(ev.changed.begin(), ev.changed.end());
    ev.changed.erase(std::unique(ev.changed.begin(), ev.changed.end()), ev.changed.end());
    return ev;
}

void RocketClient::read(long long now_ms, RocketEvents& ev) {
    std::string why;
    const bool alive = transport_.receive(inbox_, why);
    std::size_t used = 0;
    const auto bytes = [&] { return std::span<const std::uint8_t>(inbox_).subspan(used); };
    if (phase_ == Phase::greeting) {
        switch (rocket::check_greeting(bytes())) {
        case rocket::GreetingStatus::wrong:
            drop("the program at " + address_.text() +
                     " is not a Rocket editor (its greeting is "
                     "not 'hello, demo!'); dropped",
                 now_ms, ev, true);
            return;
        case rocket::GreetingStatus::need_more:
            if (!alive)
                drop("connection to " + address_.text() + " lost (" + why + ")", now_ms, ev, false);
            return;
        case rocket::GreetingStatus::ok:
            break;
        }
        used += rocket::kServerGreeting.size();
        std::vector<std::uint8_t> requests;
        for (const RocketTrack& t : tracks_)
            rocket::append_get_track(t.name, requests);
        // The editor sends every key again: what it had before a loss is kept
        // until then, but rows it no longer has must not linger.
        for (RocketTrack& t : tracks_)
            t.keys.clear();
        full_told_.assign(tracks_.size(), false);
        phase_ = Phase::connected;
        was_connected_ = true;
        told_waiting_ = false;
        ev.messages.push_back("rocket: connected to " + address_.text() + ", asked for " +
                              std::to_string(tracks_.size()) + " tracks");
        if (!send(requests, now_ms, ev)) return;
    }
    const auto count = static_cast<std::uint32_t>(tracks_.size());
    while (phase_ == Phase::connected) {
        const rocket::Decoded d = rocket::decode_command(bytes(), count);
        if (d.status == rocket::Decoded::Status::need_more) break;
        if (d.status == rocket::Decoded::Status::garbage) {
            drop("garbage from the editor (" + d.error + "); connection dropped", now_ms, ev, true);
            return;
        }
        used += d.size;
        const rocket::EditorCommand& c = d.command;
        switch (c.command) {
        case rocket::Command::set_key:
            if (set_rocket_key(tracks_[c.track], {c.row, c.value, c.type})) {
                ev.changed.push_back(c.track);
            } else if (!full_told_[c.track]) {
                full_told_[c.track] = true;
                ev.messages.push_back("rocket: the editor sent " +
                                      std::to_string(kMaxKeysPerTrack) + " keys for track '" +
                                      tracks_[c.track].name +
                                      "', the most a track takes: further keys are ignored");
            }
            break;
        case rocket::Command::delete_key:
            if (delete_rocket_key(tracks_[c.track], c.row)) ev.changed.push_back(c.track);
            break;
        case rocket::Command::set_row:
            ev.seek_row = c.row;
            sent_row_ = c.row; // the editor knows where it is
            break;
        case rocket::Command::pause:
            ev.paused = c.paused;
            break;
        default:
            ev.save = true;
            break;
        }
    }
    inbox_.erase(inbox_.begin(), inbox_.begin() + static_cast<std::ptrdiff_t>(used));
    if (!alive && phase_ != Phase::waiting)
        drop("connection to " + address_.text() + " lost (" + why + ")", now_ms, ev, false);
}

void RocketClient::playing_row(std::uint32_t row, long long now_ms, RocketEvents& ev) {
    if (phase_ != Phase::connected || sent_row_ == row) return;
    std::vector<std::uint8_t> b;
    rocket::append_set_row(row, b);
    if (send(b, now_ms, ev)) sent_row_ = row;
}

} // namespace knot::cli
