// A scripted GNU Rocket editor for the tests: a TCP server on 127.0.0.1 with
// a port the system picks (so tests never collide), accepting one client and
// speaking the protocol byte for byte as the test dictates. Written here from
// the protocol's description, independently of knot's codec. Every wait is
// bounded, so a broken client fails a check instead of hanging the suite.
#pragma once

#include <arpa/inet.h>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <functional>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

namespace knot::test {

class ScriptedEditor {
  public:
    ScriptedEditor() {
        listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        const int one = 1;
        ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
            ::listen(listen_fd_, 4) != 0)
            throw std::runtime_error(std::string("test editor: ") + std::strerror(errno));
        socklen_t len = sizeof a;
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
    }
    ~ScriptedEditor() {
        drop();
        ::close(listen_fd_);
    }
    ScriptedEditor(const ScriptedEditor&) = delete;
    ScriptedEditor& operator=(const ScriptedEditor&) = delete;

    std::uint16_t port() const { return port_; }

    // Accepts a client, running `pump` (the client's update) between polls;
    // false when none came within the bound.
    bool accept(const std::function<void()>& pump) {
        drop();
        for (int i = 0; i < 400; ++i) {
            pump();
            pollfd p{listen_fd_, POLLIN, 0};
            if (::poll(&p, 1, 5) > 0) {
                fd_ = ::accept(listen_fd_, nullptr, nullptr);
                return fd_ >= 0;
            }
        }
        return false;
    }

    // Reads exactly n bytes (pumping the client meanwhile); fewer when the
    // bound ran out or the client closed.
    std::vector<std::uint8_t> read(std::size_t n, const std::function<void()>& pump) {
        std::vector<std::uint8_t> out;
        for (int i = 0; i < 400 && out.size() < n; ++i) {
            pump();
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 5) <= 0) continue;
            std::uint8_t buf[256];
            const ssize_t got = ::recv(fd_, buf, std::min(sizeof buf, n - out.size()), 0);
            if (got <= 0) break;
            out.insert(out.end(), buf, buf + got);
        }
        return out;
    }

    // True when the client closed the connection within the bound.
    bool closed_by_client(const std::function<void()>& pump) {
        for (int i = 0; i < 400; ++i) {
            pump();
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 5) <= 0) continue;
            std::uint8_t b;
            const ssize_t got = ::recv(fd_, &b, 1, 0);
            if (got == 0) return true;
            if (got < 0) return errno == ECONNRESET;
        }
        return false;
    }

    void write(const std::vector<std::uint8_t>& bytes) {
        std::size_t sent = 0;
        while (sent < bytes.size()) {
            const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
            if (n <= 0) throw std::runtime_error("test editor: send failed");
            sent += static_cast<std::size_t>(n);
        }
    }
    void write(const std::string& s) { write(std::vector<std::uint8_t>(s.begin(), s.end())); }

    // Closes the connection to the client (the editor quit).
    void drop() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

    // Commands as the editor sends them: big-endian u32 fields.
    static void u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
        b.push_back(static_cast<std::uint8_t>(v >> 24));
        b.push_back(static_cast<std::uint8_t>(v >> 16));
        b.push_back(static_cast<std::uint8_t>(v >> 8));
        b.push_back(static_cast<std::uint8_t>(v));
    }
    static std::vector<std::uint8_t> set_key(std::uint32_t track, std::uint32_t row, float value,
                                             std::uint8_t type) {
        std::vector<std::uint8_t> b = {0};
        u32(b, track);
        u32(b, row);
        std::uint32_t bits = 0;
        std::memcpy(&bits, &value, 4);
        u32(b, bits);
        b.push_back(type);
        return b;
    }
    static std::vector<std::uint8_t> delete_key(std::uint32_t track, std::uint32_t row) {
        std::vector<std::uint8_t> b = {1};
        u32(b, track);
        u32(b, row);
        return b;
    }
    static std::vector<std::uint8_t> set_row(std::uint32_t row) {
        std::vector<std::uint8_t> b = {3};
        u32(b, row);
        return b;
    }
    static std::vector<std::uint8_t> pause(bool on) { return {4, static_cast<std::uint8_t>(on)}; }
    static std::vector<std::uint8_t> save() { return {5}; }

    // The bytes of GET_TRACK for a name, as the client must send them.
    static std::vector<std::uint8_t> get_track(const std::string& name) {
        std::vector<std::uint8_t> b = {2};
        u32(b, static_cast<std::uint32_t>(name.size()));
        b.insert(b.end(), name.begin(), name.end());
        return b;
    }

  private:
    int listen_fd_ = -1;
    int fd_ = -1;
    std::uint16_t port_ = 0;
};

} // namespace knot::test
