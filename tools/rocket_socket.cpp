// POSIX sockets for the Rocket client: a non-blocking connect polled each
// frame (to each address the host resolved to in turn, until one answers; one
// that gives no answer within a second is left for the next),
// reads of what arrived (a frame's worth at most), writes queued when the
// socket is full (up to kRocketUnsentMax, then the editor is taken for gone).
#include "tools/rocket_socket.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace knot::cli {

namespace {

class TcpTransport final : public RocketTransport {
  public:
    TcpTransport(const std::vector<std::string>& hosts, std::uint16_t port) {
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        const std::string service = std::to_string(port);
        for (const std::string& host : hosts) {
            addrinfo* res = nullptr;
            const int err = getaddrinfo(host.c_str(), service.c_str(), &hints, &res);
            if (err != 0 && resolve_error_ == 0) resolve_error_ = err;
            for (const addrinfo* a = res; a != nullptr; a = a->ai_next) {
                Candidate c;
                std::memcpy(&c.addr, a->ai_addr, a->ai_addrlen);
                c.len = a->ai_addrlen;
                c.family = a->ai_family;
                candidates_.push_back(c);
            }
            if (res != nullptr) freeaddrinfo(res);
        }
    }
    ~TcpTransport() override { close(); }

    bool open(std::string& why) override {
        close();
        if (candidates_.empty()) {
            why = std::string("cannot resolve the host: ") +
                  (resolve_error_ != 0 ? gai_strerror(resolve_error_) : "no address");
            return false;
        }
        next_ = 0;
        return connect_next(why);
    }

    State poll(std::string& why) override {
        if (fd_ < 0) return State::closed;
        pollfd p{fd_, POLLOUT, 0};
        const int n = ::poll(&p, 1, 0);
        if (n == 0) return State::connecting;
        int err = 0;
        socklen_t len = sizeof err;
        if (n < 0 || ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0 || err != 0) {
            why = std::strerror(n < 0 ? errno : err);
            // The next address of the name, if any: RocketEditor listens on
            // IPv4 only, and "localhost" is ::1 before 127.0.0.1 on many systems.
            if (try_next(why)) return State::connecting;
            close();
            return State::closed;
        }
        return State::open;
    }

    bool try_next(std::string& why) override {
        if (next_ >= candidates_.size()) return false;
        close();
        return connect_next(why);
    }

    bool receive(std::vector<std::uint8_t>& into, std::string& why) override {
        if (fd_ < 0) {
            why = "not connected";
            return false;
        }
        if (!flush(why)) return false;
        std::uint8_t buf[4096];
        for (std::size_t got = 0; got < kRocketReceiveMax;) {
            const ssize_t n = ::recv(fd_, buf, std::min(sizeof buf, kRocketReceiveMax - got), 0);
            if (n > 0) {
                into.insert(into.end(), buf, buf + n);
                got += static_cast<std::size_t>(n);
                continue;
            }
            if (n == 0) {
                why = "the editor closed the connection";
                return false;
            }
            if (errno == EINTR) continue;
            if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
            why = std::strerror(errno);
            return false;
        }
        return true; // the rest next frame
    }

    bool send(std::span<const std::uint8_t> bytes, std::string& why) override {
        if (fd_ < 0) {
            why = "not connected";
            return false;
        }
        outbox_.insert(outbox_.end(), bytes.begin(), bytes.end());
        if (!flush(why)) return false;
        if (outbox_.size() <= kRocketUnsentMax) return true;
        why = kRocketNotReading;
        return false;
    }

    void close() override {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        outbox_.clear();
    }

  private:
    // Starts a non-blocking connect to the next candidate address that takes
    // one; false with the last reason when none is left.
    bool connect_next(std::string& why) {
        while (next_ < candidates_.size()) {
            const Candidate& c = candidates_[next_++];
            fd_ = ::socket(c.family, SOCK_STREAM, 0);
            if (fd_ < 0 || ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK) != 0) {
                why = std::strerror(errno);
                close();
                continue;
            }
            const int one = 1;
            ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one); // rows go out at once
            if (::connect(fd_, reinterpret_cast<const sockaddr*>(&c.addr), c.len) == 0 ||
                errno == EINPROGRESS)
                return true;
            why = std::strerror(errno);
            close();
        }
        return false;
    }

    bool flush(std::string& why) {
        std::size_t sent = 0;
        while (sent < outbox_.size()) {
            const ssize_t n =
                ::send(fd_, outbox_.data() + sent, outbox_.size() - sent, MSG_NOSIGNAL);
            if (n > 0) {
                sent += static_cast<std::size_t>(n);
                continue;
            }
            if (n < 0 && errno == EINTR) continue;
            if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
            why = std::strerror(errno);
            return false;
        }
        outbox_.erase(outbox_.begin(), outbox_.begin() + static_cast<std::ptrdiff_t>(sent));
        return true;
    }

    struct Candidate {
        sockaddr_storage addr{};
        socklen_t len = 0;
        int family = AF_INET;
    };
    std::vector<Candidate> candidates_; // every address the hosts resolved to, in order
    std::size_t next_ = 0;              // the next one to try
    int resolve_error_ = 0;
    int fd_ = -1;
    std::vector<std::uint8_t> outbox_;
};

} // namespace

std::unique_ptr<RocketTransport> make_tcp_transport(const RocketAddress& address) {
    return make_tcp_transport({address.host}, address.port);
}

std::unique_ptr<RocketTransport> make_tcp_transport(const std::vector<std::string>& hosts,
                                                    std::uint16_t port) {
    return std::make_unique<TcpTransport>(hosts, port);
}

} // namespace knot::cli
