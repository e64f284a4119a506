// POSIX sockets for the Rocket client: a non-blocking connect polled each
// frame, reads of whatever arrived, writes queued when the socket is full.
#include "tools/rocket_socket.hpp"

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
    explicit TcpTransport(const RocketAddress& a) {
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        addrinfo* res = nullptr;
        const std::string port = std::to_string(a.port);
        resolve_error_ = getaddrinfo(a.host.c_str(), port.c_str(), &hints, &res);
        if (resolve_error_ == 0 && res != nullptr) {
            std::memcpy(&addr_, res->ai_addr, res->ai_addrlen);
            addr_len_ = res->ai_addrlen;
            family_ = res->ai_family;
        }
        if (res != nullptr) freeaddrinfo(res);
    }
    ~TcpTransport() override { close(); }

    bool open(std::string& why) override {
        close();
        if (resolve_error_ != 0) {
            why = std::string("cannot resolve the host: ") + gai_strerror(resolve_error_);
            return false;
        }
        fd_ = ::socket(family_, SOCK_STREAM, 0);
        if (fd_ < 0 || ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK) != 0) {
            why = std::strerror(errno);
            close();
            return false;
        }
        const int one = 1;
        ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one); // rows go out at once
        if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr_), addr_len_) != 0 &&
            errno != EINPROGRESS) {
            why = std::strerror(errno);
            close();
            return false;
        }
        return true;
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
            close();
            return State::closed;
        }
        return State::open;
    }

    bool receive(std::vector<std::uint8_t>& into, std::string& why) override {
        if (fd_ < 0) {
            why = "not connected";
            return false;
        }
        if (!flush(why)) return false;
        std::uint8_t buf[4096];
        for (;;) {
            const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
            if (n > 0) {
                into.insert(into.end(), buf, buf + n);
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
    }

    bool send(std::span<const std::uint8_t> bytes, std::string& why) override {
        if (fd_ < 0) {
            why = "not connected";
            return false;
        }
        outbox_.insert(outbox_.end(), bytes.begin(), bytes.end());
        return flush(why);
    }

    void close() override {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        outbox_.clear();
    }

  private:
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

    sockaddr_storage addr_{};
    socklen_t addr_len_ = 0;
    int family_ = AF_INET;
    int resolve_error_ = 0;
    int fd_ = -1;
    std::vector<std::uint8_t> outbox_;
};

} // namespace

std::unique_ptr<RocketTransport> make_tcp_transport(const RocketAddress& address) {
    return std::make_unique<TcpTransport>(address);
}

} // namespace knot::cli
