// tangents.hpp on its own: catmull-rom and auto-clamped tangents for
// hand-computed neighbourhoods, their rounding, and the checked
// preconditions. (tcb against 3D Studio: test_tcb_3ds.cpp.)
#include "splines/tangents.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace knot;

namespace {

TangentInput both(std::int64_t dprev, std::int64_t dnext, std::int64_t lprev, std::int64_t lnext) {
    return {true, true, dprev, dnext, lprev, lnext};
}

} // namespace

TEST_CASE("catmull-rom: the velocity across the key, scaled to each side's length") {
    // (p[i+1] - p[i-1]) / 40 frames = 3000 / 40 per frame: in = 75 * 10, out = 75 * 30.
    KeyTangents t = catmull_rom_tangents(both(1000, 2000, 10, 30));
    CHECK(t.in == 750);
    CHECK(t.out == 2250);
    // Even spacing: both tangents are half the chord p[i+1] - p[i-1].
    t = catmull_rom_tangents(both(-300, 100, 5, 5));
    CHECK(t.in == -100);
    CHECK(t.out == -100);
    // Rounding: 1 * 1 / 3 = 0.333 -> 0, 1 * 2 / 3 = 0.667 -> 1; halves away from zero.
    t = catmull_rom_tangents(both(0, 1, 1, 2));
    CHECK(t.in == 0);
    CHECK(t.out == 1);
    t = catmull_rom_tangents(both(0, -1, 1, 1));
    CHECK(t.in == -1); // -0.5 -> -1
    CHECK(t.out == -1);
    // End keys: the chord to the one neighbour.
    CHECK(catmull_rom_tangents({false, true, 0, 700, 0, 9}).out == 700);
    CHECK(catmull_rom_tangents({true, false, -40, 0, 3, 0}).in == -40);
}

TEST_CASE("auto-clamped: flat at extremes and plateaus, clamped to 3x the chord") {
    CHECK(auto_clamped_tangents(both(100, -50, 10, 10)).out == 0); // a peak
    CHECK(auto_clamped_tangents(both(100, -50, 10, 10)).in == 0);
    CHECK(auto_clamped_tangents(both(0, 50, 10, 10)).out == 0); // a plateau before
    // Monotone, no clamp needed: catmull-rom (100 + 50) / 20 per frame.
    KeyTangents t = auto_clamped_tangents(both(100, 50, 10, 10));
    CHECK(t.in == 75);
    CHECK(t.out == 75);
    // Steep then shallow: catmull-rom would give out = (1000 + 10) * 10/20 = 505,
    // more than 3 * 10; the velocity is clamped to 30 / 10 per frame on both sides.
    t = auto_clamped_tangents(both(1000, 10, 10, 10));
    CHECK(t.out == 30);
    CHECK(t.in == 30);
    // Downhill mirrors uphill.
    t = auto_clamped_tangents(both(-1000, -10, 10, 10));
    CHECK(t.out == -30);
    CHECK(t.in == -30);
    // Uneven: velocity min(1010/30, 3*10/20, 3*1000/10) = 1.5 per frame: in 15, out 30.
    t = auto_clamped_tangents(both(1000, 10, 10, 20));
    CHECK(t.in == 15);
    CHECK(t.out == 30);
    CHECK(auto_clamped_tangents({false, true, 0, -64, 0, 4}).out == -64);
}

TEST_CASE("the preconditions are checked") {
    CHECK_THROWS_AS(catmull_rom_tangents({false, false, 0, 0, 0, 0}), std::invalid_argument);
    CHECK_THROWS_AS(catmull_rom_tangents(both(65536, 0, 1, 1)), std::invalid_argument);
    CHECK_THROWS_AS(catmull_rom_tangents(both(0, -65536, 1, 1)), std::invalid_argument);
    CHECK_THROWS_AS(auto_clamped_tangents(both(1, 1, 0, 1)), std::invalid_argument);
    CHECK_THROWS_AS(tcb_tangents(both(1, 1, 1, (std::int64_t{1} << 26) + 1), Tcb{}),
                    std::invalid_argument);
    CHECK_NOTHROW(catmull_rom_tangents(both(65535, -65535, 1, std::int64_t{1} << 26)));
}
