// Numbers of two to four bytes in files and on the wire, assembled byte by
// byte so they read and write the same on any host: little-endian (WAV, Ogg,
// tracker modules, Rocket's .track files) and big-endian (PNG chunks, the
// Rocket protocol). One copy for every format knot reads or writes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace knot {

// The n-byte (1..4) number at b[at]; b is a pointer to bytes or any
// container of char or std::uint8_t (the caller has checked the range).
template <class Bytes> constexpr std::uint32_t read_le(const Bytes& b, std::size_t at, int n = 4) {
    std::uint32_t v = 0;
    for (int i = n - 1; i >= 0; --i)
        v = v << 8 | static_cast<std::uint8_t>(b[at + static_cast<std::size_t>(i)]);
    return v;
}

template <class Bytes> constexpr std::uint32_t read_be(const Bytes& b, std::size_t at, int n = 4) {
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i)
        v = v << 8 | static_cast<std::uint8_t>(b[at + static_cast<std::size_t>(i)]);
    return v;
}

// The low n bytes (1..4) of v appended to out.
inline void append_le(std::vector<std::uint8_t>& out, std::uint32_t v, int n = 4) {
    for (int i = 0; i < n; ++i)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

inline void append_be(std::vector<std::uint8_t>& out, std::uint32_t v, int n = 4) {
    for (int i = n - 1; i >= 0; --i)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// The low n bytes (1..4) of v over the n bytes at p (a length filled in later).
constexpr void store_be(std::uint8_t* p, std::uint32_t v, int n = 4) {
    for (int i = 0; i < n; ++i)
        p[i] = static_cast<std::uint8_t>(v >> (8 * (n - 1 - i)));
}

} // namespace knot
