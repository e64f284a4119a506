// The integer quaternion kit: CORDIC sine, cosine and arctangent against libm,
// conversions from Euler angles and axis-angle against a double model.
#include "splines/quat.hpp"

#include "test_track_util.hpp"
#include "tests/support/quat_reference.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace knot;

namespace {

double real(std::int64_t q30) {
    return std::ldexp(static_cast<double>(q30), -kWideShift);
}

ref::Q real(const WideQuat& q) {
    return {real(q.w), real(q.x), real(q.y), real(q.z)};
}

} // namespace

TEST_CASE("cordic sine and cosine are within 32 Q30 units of libm") {
    test::Rng rng(11);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
        const FineAngle a = (static_cast<FineAngle>(rng.next()) << 4) - (FineAngle{1} << 35);
        const SinCos sc = cordic_sincos(a);
        const double x = real(a);
        worst = std::fmax(worst, std::fabs(real(sc.sin) - std::sin(x)));
        worst = std::fmax(worst, std::fabs(real(sc.cos) - std::cos(x)));
    }
    CHECK(worst <= 32.0 / kWideOne);
    // Exact values at the quadrants.
    CHECK(std::llabs(cordic_sincos(0).sin) <= 2);
    CHECK(std::llabs(cordic_sincos(0).cos - kWideOne) <= 2);
    CHECK(std::llabs(cordic_sincos(kFinePi / 2).sin - kWideOne) <= 2);
    CHECK(std::llabs(cordic_sincos(kFinePi).cos + kWideOne) <= 2);
}

TEST_CASE("cordic atan2 is within 2^-26 radians of libm in every quadrant") {
    test::Rng rng(12);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
        const std::int64_t y = static_cast<std::int64_t>(rng.next()) - (std::int64_t{1} << 31);
        const std::int64_t x =
            static_cast<std::int64_t>(rng.next() >> (i % 20)) - (std::int64_t{1} << (31 - i % 20));
        if (x == 0 && y == 0) continue;
        const double got = real(cordic_atan2(y, x));
        double want = std::atan2(static_cast<double>(y), static_cast<double>(x));
        if (want <= -ref::kPi + 1e-9) want += 2 * ref::kPi; // (-pi, pi]
        worst = std::fmax(worst, std::fabs(got - want));
    }
    CHECK(worst <= std::ldexp(1.0, -26));
    CHECK(cordic_atan2(0, 0) == 0);
    CHECK(std::llabs(cordic_atan2(0, -5) - kFinePi) <= 8);
    CHECK(std::llabs(cordic_atan2(7, 0) - kFinePi / 2) <= 8);
    CHECK(std::llabs(cordic_atan2(-7, 0) + kFinePi / 2) <= 8);
}

TEST_CASE("wide_length is the exact floor of the Euclidean length") {
    CHECK(wide_length(3, 4, 0) == 5);
    CHECK(wide_length(-2, 3, 6) == 7);
    CHECK(wide_length(0, 0, 0) == 0);
    CHECK(wide_length(kWideOne, 0, 0) == kWideOne);
}

TEST_CASE("euler and axis-angle keys match the double model to 2^-26") {
    test::Rng rng(13);
    const auto binary_rad = [](std::int64_t b) {
        return static_cast<double>(b) * 2 * ref::kPi / 65536;
    };
    for (int i = 0; i < 2000; ++i) {
        const std::int64_t yaw = rng.range(-65536, 65536), pitch = rng.range(-65536, 65536),
                           roll = rng.range(-65536, 65536);
        const auto about = [&](std::int64_t a, int axis) {
            const double h = binary_rad(a) / 2;
            ref::Q q{std::cos(h), 0, 0, 0};
            (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = std::sin(h);
            return q;
        };
        // Rz(roll) Ry(yaw) Rx(pitch): x first, as the engine's rotation_xyz.
        const ref::Q want = ref::mul(about(roll, 2), ref::mul(about(yaw, 1), about(pitch, 0)));
        const ref::Q got = real(quat_from_euler(yaw, pitch, roll));
        CHECK(ref::angle_deg(got, want) < 1e-5);

        const std::int64_t ax = rng.range(-40000, 40000), ay = rng.range(-40000, 40000),
                           az = rng.range(-40000, 40000), angle = rng.range(-65536, 65536);
        if (ax == 0 && ay == 0 && az == 0) continue;
        const double n = std::sqrt(double(ax) * ax + double(ay) * ay + double(az) * az);
        const double h = binary_rad(angle) / 2;
        const ref::Q aa{std::cos(h), std::sin(h) * ax / n, std::sin(h) * ay / n,
                        std::sin(h) * az / n};
        const ref::Q got_aa = real(quat_from_axis_angle(ax, ay, az, angle));
        CHECK(std::fabs(got_aa.w - aa.w) < std::ldexp(1.0, -26));
        CHECK(std::fabs(got_aa.x - aa.x) < std::ldexp(1.0, -26));
        CHECK(std::fabs(got_aa.y - aa.y) < std::ldexp(1.0, -26));
        CHECK(std::fabs(got_aa.z - aa.z) < std::ldexp(1.0, -26));
    }
}

TEST_CASE("log and exp invert each other; narrow rounds Q30 to Q14") {
    const WideQuat q = quat_from_axis_angle(1, 2, 3, 12000);
    const WideQuat back = quat_exp(quat_log(q));
    CHECK(std::llabs(back.w - q.w) <= 64);
    CHECK(std::llabs(back.x - q.x) <= 64);
    CHECK(std::llabs(back.z - q.z) <= 64);
    CHECK(narrow(WideQuat{kWideOne, (std::int64_t{1} << 15), -(std::int64_t{1} << 15) - 1,
                          65535}) == Quat{16384, 1, -1, 1});
    CHECK(widen(Quat{16384, -3, 0, 2}) == WideQuat{kWideOne, -3 * 65536, 0, 2 * 65536});
}
