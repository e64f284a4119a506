// Byte order helpers: hand-computed values in both orders, from every kind
// of byte source the formats use (std::string with bytes above 0x7F, vectors,
// raw pointers).
#include "splines/byte_order.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace knot;

TEST_CASE("read_le and read_be assemble 1 to 4 bytes, high bytes unsigned") {
    const std::string s("\x01\x80\xFE\xFF\x7F", 5);
    CHECK(read_le(s, 0) == 0xFFFE8001u);
    CHECK(read_be(s, 0) == 0x0180FEFFu);
    CHECK(read_le(s, 1, 2) == 0xFE80u);
    CHECK(read_be(s, 1, 2) == 0x80FEu);
    CHECK(read_le(s, 3, 1) == 0xFFu);
    CHECK(read_be(s, 2, 3) == 0xFEFF7Fu);
    const std::vector<std::uint8_t> v = {0x12, 0x34, 0x56, 0x78};
    CHECK(read_le(v, 0) == 0x78563412u);
    CHECK(read_be(v, 0) == 0x12345678u);
    const std::uint8_t* p = v.data();
    CHECK(read_le(p, 2, 2) == 0x7856u);
    CHECK(read_be(p, 2, 2) == 0x5678u);
}

TEST_CASE("append_le, append_be and store_be write the low bytes in their order") {
    std::vector<std::uint8_t> out;
    append_le(out, 0xA1B2C3D4u);
    append_be(out, 0xA1B2C3D4u);
    append_le(out, 0x0102u, 2);
    append_be(out, 0x0102u, 2);
    CHECK(out == std::vector<std::uint8_t>{0xD4, 0xC3, 0xB2, 0xA1, 0xA1, 0xB2, 0xC3, 0xD4, 0x02,
                                           0x01, 0x01, 0x02});
    // Each reads back what the other order's writer wrote reversed.
    CHECK(read_le(out, 0) == 0xA1B2C3D4u);
    CHECK(read_be(out, 4) == 0xA1B2C3D4u);
    CHECK(read_le(out, 8, 2) == 0x0102u);
    CHECK(read_be(out, 10, 2) == 0x0102u);
    store_be(out.data() + 1, 0x0A0B0Cu, 3); // over bytes 1..3, the rest untouched
    CHECK(out[0] == 0xD4);
    CHECK(out[1] == 0x0A);
    CHECK(out[2] == 0x0B);
    CHECK(out[3] == 0x0C);
    CHECK(out[4] == 0xA1);
}
