// The integer hash behind the starfield and the synth's noise seeds: fixed
// values (lowbias32 by hand), so a change to it cannot pass unnoticed.
#include "engine/hash.hpp"

#include <doctest/doctest.h>

TEST_CASE("hash32 is a fixed integer mix") {
    static_assert(knot::hash32(0) == 0);
    CHECK(knot::hash32(1) == 1753845952u);
    CHECK(knot::hash32(2) == 3507691905u);
    CHECK(knot::hash32(12345) == 0x912efcf7u);
}
