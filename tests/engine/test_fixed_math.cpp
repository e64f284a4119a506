// The sine table, fixed-point vectors and matrices, integer square root.
#include "engine/fixed_math.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

using namespace knot;

TEST_CASE("sine table holds exact Q14 values at known angles") {
    CHECK(sin_q14(0) == 0);
    CHECK(sin_q14(kAngleTurn / 4) == 16384);
    CHECK(sin_q14(kAngleTurn / 8) == 11585);
    CHECK(sin_q14(kAngleTurn / 12) == 8192); // 30 degrees: 682.67 table steps, interpolated
    CHECK(sin_q14(kAngleTurn / 2) == 0);
    CHECK(sin_q14(3 * kAngleTurn / 4) == -16384);
    CHECK(kSineTable[1] == 25);
    CHECK(sin_q14(8) == 13); // halfway to entry 1
    CHECK(cos_q14(kAngleTurn / 2) == -16384);
    CHECK(sin_q14(kAngleTurn + 100) == sin_q14(100)); // angles wrap
}

TEST_CASE("sine table is symmetric and within half an LSB of the true sine") {
    int asymmetric = 0, far = 0;
    for (int k = 0; k < kSineEntries; ++k) {
        if (kSineTable[k] != -kSineTable[(k + kSineEntries / 2) % kSineEntries]) ++asymmetric;
        if (kSineTable[k] != kSineTable[(kSineEntries / 2 - k + kSineEntries) % kSineEntries])
            ++asymmetric;
        const double exact = 16384.0 * std::sin(6.283185307179586 * k / kSineEntries);
        if (std::fabs(kSineTable[k] - exact) > 0.5 + 1e-9) ++far;
    }
    CHECK(asymmetric == 0);
    CHECK(far == 0);
}

TEST_CASE("integer square root and normalisation are exact") {
    CHECK(isqrt64(99) == 9);
    CHECK(isqrt64(100) == 10);
    CHECK(isqrt64(std::uint64_t{1} << 62) == (std::uint64_t{1} << 31));
    CHECK(normalize_q14(Vec3{3, 4, 0}) == Vec3{9830, 13107, 0});
    CHECK(normalize_q14(Vec3{0, 0, -1}) == Vec3{0, 0, -16384});
    CHECK(normalize_q14(Vec3l{std::int64_t{1} << 40, 0, 0}) == Vec3{16384, 0, 0});
    CHECK(normalize_q14(Vec3{}) == Vec3{});
}

TEST_CASE("Q14 matrices multiply with rounding") {
    Mat3 half = identity_mat3();
    half.m[0][0] = 8192;
    CHECK(half * Vec3{3, 4, 5} == Vec3{2, 4, 5});   // 1.5 rounds up to 2
    CHECK(half * Vec3{-3, 4, 5} == Vec3{-1, 4, 5}); // -1.5 rounds up to -1
    const Mat3 p = half * half;
    CHECK(p.m[0][0] == 4096);
    CHECK(transpose(p).m[0][0] == 4096);
    CHECK(floor_div(-7, 2) == -4);
    CHECK(floor_div(7, 2) == 3);
    CHECK(floor_div(-8, 2) == -4);
}
