// The PNG rows' deflate encoder: every stream is checked by zlib's own
// inflate (the independent reference), on data built to reach each part of
// the format: no matches, long runs, matches at the window's edge, many
// blocks, code lengths that need limiting, every pixel size.
#include "engine/deflate.hpp"

#include <doctest/doctest.h>

#include <zlib.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

using namespace knot;

namespace {

using Bytes = std::vector<unsigned char>;

struct Lcg {
    std::uint32_t s;
    std::uint32_t next() { return s = s * 1664525u + 1013904223u; }
};

// zlib's inflate of `z`, which must be one complete zlib stream of `size`
// bytes (a stream that decodes to more, or leaves input over, fails).
Bytes inflate_exact(const Bytes& z, std::size_t size) {
    Bytes out(size + 16);
    z_stream s{};
    REQUIRE(inflateInit(&s) == Z_OK);
    s.next_in = const_cast<unsigned char*>(z.data());
    s.avail_in = static_cast<uInt>(z.size());
    s.next_out = out.data();
    s.avail_out = static_cast<uInt>(out.size());
    const int rc = inflate(&s, Z_FINISH);
    CHECK(rc == Z_STREAM_END);
    CHECK(s.avail_in == 0);
    out.resize(s.total_out);
    inflateEnd(&s);
    return out;
}

Bytes pack(const Bytes& data, std::size_t row_bytes, std::size_t pixel_bytes) {
    Bytes z;
    deflate_rows(data.data(), data.size() / row_bytes, row_bytes, pixel_bytes, z);
    return z;
}

void check_round_trip(const Bytes& data, std::size_t row_bytes, std::size_t pixel_bytes) {
    const Bytes z = pack(data, row_bytes, pixel_bytes);
    CHECK(inflate_exact(z, data.size()) == data);
    // The worst case is bounded: at most a few bytes over the input, plus headers.
    CHECK(z.size() <= data.size() + data.size() / 8 + 1024);
}

// Rows of `w` pixels of `pb` bytes, each led by a filter byte, from `f(x, y, byte)`.
template <class F> Bytes image(std::size_t w, std::size_t h, std::size_t pb, F f) {
    Bytes d;
    for (std::size_t y = 0; y < h; ++y) {
        d.push_back(1);
        for (std::size_t i = 0; i < w * pb; ++i)
            d.push_back(static_cast<unsigned char>(f(i / pb, y, i % pb)));
    }
    return d;
}

} // namespace

TEST_CASE("deflate_rows round-trips through zlib's inflate for every kind of content") {
    Lcg r{7};
    for (std::size_t pb : {1, 2, 3, 4}) {
        CAPTURE(pb);
        // Noise: no matches at all (the distance code is a placeholder).
        check_round_trip(image(320, 200, pb, [&](auto, auto, auto) { return r.next() >> 24; }),
                         1 + 320 * pb, pb);
        // Zeros: runs of maximal matches at the smallest distance.
        check_round_trip(image(320, 200, pb, [](auto, auto, auto) { return 0; }), 1 + 320 * pb, pb);
        // Each row the one above: matches one row back.
        Bytes row;
        for (int i = 0; i < 999; ++i)
            row.push_back(static_cast<unsigned char>(r.next() >> 24));
        check_round_trip(
            image(333, 90, pb, [&](auto x, auto, auto b) { return row[(x * pb + b) % 999]; }),
            1 + 333 * pb, pb);
        // Short repeats and noise mixed, on narrow and odd-sized rows.
        for (std::size_t w : {1, 2, 3, 5, 17, 86, 87, 1000}) {
            CAPTURE(w);
            check_round_trip(image(w, 37, pb,
                                   [&](auto x, auto y, auto b) {
                                       return (x / 7 + y) % 3 == 0 ? (r.next() >> 24)
                                                                   : (x % 4) * 10 + b;
                                   }),
                             1 + w * pb, pb);
        }
    }
}

TEST_CASE("deflate_rows: matches reach 32768 bytes back and no further") {
    // 200 random bytes, zeros, and the same 200 bytes again `distance` on
    // (one-byte pixels: every byte may start a match). At 32768 they become
    // one match, at 32769 they must stay literals: the stream is then about
    // 200 bytes longer, and both inflate exactly.
    auto stream = [](std::size_t distance) {
        Lcg r{99};
        Bytes d(1 + distance + 200 + 50, 0);
        d[0] = 1;
        for (std::size_t i = 1; i <= 200; ++i)
            d[i + distance] = d[i] = static_cast<unsigned char>(r.next() >> 24);
        const Bytes z = pack(d, d.size(), 1);
        CHECK(inflate_exact(z, d.size()) == d);
        return z.size();
    };
    const std::size_t inside = stream(32768), outside = stream(32769), near = stream(32767);
    CAPTURE(inside);
    CAPTURE(outside);
    CHECK(inside + 150 < outside);
    CHECK(near + 150 < outside);
}

TEST_CASE("deflate_rows limits code lengths to 15 bits when the counts are Fibonacci numbers") {
    // Byte i appears fib(i + 1) times, in a fixed shuffled order: an
    // unconstrained Huffman code would be 25 bits deep, beyond what deflate
    // can state. Rows of one byte after the filter byte: too short for any
    // match, so every byte is a literal of that skewed alphabet.
    Bytes d;
    std::uint32_t a = 1, b = 1;
    for (int sym = 0; sym < 26; ++sym) {
        d.insert(d.end(), a, static_cast<unsigned char>(sym));
        const std::uint32_t c = a + b;
        a = b;
        b = c;
    }
    Lcg r{3};
    for (std::size_t i = d.size() - 1; i > 0; --i)
        std::swap(d[i], d[r.next() % (i + 1)]);
    if (d.size() % 2 != 0) d.pop_back();
    const Bytes z = pack(d, 2, 1);
    CHECK(inflate_exact(z, d.size()) == d);
    // About 2 bits a byte would be the entropy; a broken limit inflates badly or not at all.
    CHECK(z.size() < d.size() / 3);
}

TEST_CASE("deflate_rows: frames of many blocks, and state kept between calls") {
    // 1 MB of gradient rows with noise patches: sixteen blocks and more.
    Lcg r{5};
    const Bytes big = image(1024, 341, 3, [&](auto x, auto y, auto c) {
        return ((x / 32 + y / 32) % 5 == 0) ? (r.next() >> 24) : (x + 2 * y + 50 * c) % 256;
    });
    const Bytes small = image(4, 2, 3, [](auto x, auto y, auto c) { return x + y + c; });
    const Bytes z_big = pack(big, 1 + 1024 * 3, 3);
    CHECK(inflate_exact(z_big, big.size()) == big);
    CHECK(inflate_exact(pack(small, 13, 3), small.size()) == small);
    CHECK(pack(big, 1 + 1024 * 3, 3) == z_big); // the same bytes again after a different image
    // The stream is appended to what the vector holds.
    Bytes prefixed = {7, 8, 9};
    deflate_rows(big.data(), 341, 1 + 1024 * 3, 3, prefixed);
    CHECK(Bytes(prefixed.begin(), prefixed.begin() + 3) == Bytes{7, 8, 9});
    CHECK(Bytes(prefixed.begin() + 3, prefixed.end()) == z_big);
}

TEST_CASE("deflate_rows compresses rendered-looking frames about as well as zlib at level 1") {
    // Flat areas, gradients, a textured band and dots: what demo frames
    // hold. knot's encoder finds whole-pixel matches only; it must stay
    // within 10% of zlib's size (on the demo's frames it is 5% smaller).
    Lcg r{11};
    const Bytes frame = image(320, 200, 3, [&](auto x, auto y, auto c) -> unsigned {
        if (y < 50) return 0;                                     // black sky
        if (y < 100) return (x * 3 + c) / 5 % 256;                // gradient
        if (y < 150) return ((x ^ y) & 16) ? 200 + c : 40 * c;    // checkers
        return (r.next() % 61 == 0) ? 255 : (x % 8 == 0 ? 1 : 0); // dots
    });
    const Bytes z = pack(frame, 961, 3);
    CHECK(inflate_exact(z, frame.size()) == frame);
    uLongf zlib_size = compressBound(static_cast<uLong>(frame.size()));
    Bytes zlib_out(zlib_size);
    REQUIRE(compress2(zlib_out.data(), &zlib_size, frame.data(), static_cast<uLong>(frame.size()),
                      1) == Z_OK);
    CAPTURE(z.size());
    CAPTURE(zlib_size);
    CHECK(z.size() <= zlib_size + zlib_size / 10);
}

TEST_CASE("deflate_rows refuses shapes that are not rows of whole pixels") {
    const Bytes d(64, 0);
    Bytes z;
    CHECK_THROWS_AS(deflate_rows(nullptr, 1, 4, 3, z), std::invalid_argument);
    CHECK_THROWS_AS(deflate_rows(d.data(), 0, 4, 3, z), std::invalid_argument);
    CHECK_THROWS_AS(deflate_rows(d.data(), 2, 5, 3, z), std::invalid_argument); // 4 bytes of pixels
    CHECK_THROWS_AS(deflate_rows(d.data(), 2, 0, 1, z), std::invalid_argument);
    CHECK_THROWS_AS(deflate_rows(d.data(), 2, 4, 0, z), std::invalid_argument);
    CHECK_THROWS_AS(deflate_rows(d.data(), std::size_t{1} << 20, std::size_t{1} << 12, 1, z),
                    std::invalid_argument); // over 2^31 bytes
}
