// The quaternion -> Q14 rotation matrix path of the engine: exact cases, and
// Euler keys of an orientation track against the engine's Euler path
// (rotation_xyz) and against the exact double matrix.
#include "engine/transform.hpp"
#include "splines/orientation.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

using namespace knot;

namespace {

struct Rng {
    std::uint64_t s;
    std::int32_t range(std::int32_t lo, std::int32_t hi) {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return lo + static_cast<std::int32_t>((s >> 33) % static_cast<std::uint64_t>(hi - lo + 1));
    }
};

// Rz(roll) Ry(yaw) Rx(pitch) in double, times 16384.
std::array<std::array<double, 3>, 3> exact(double pitch, double yaw, double roll) {
    const double k = 2 * 3.14159265358979323846 / 65536;
    const double sx = std::sin(pitch * k), cx = std::cos(pitch * k), sy = std::sin(yaw * k),
                 cy = std::cos(yaw * k), sz = std::sin(roll * k), cz = std::cos(roll * k);
    const double x[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
    const double y[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    const double z[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
    double yx[3][3] = {};
    std::array<std::array<double, 3>, 3> out{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int m = 0; m < 3; ++m)
                yx[i][j] += y[i][m] * x[m][j];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            for (int m = 0; m < 3; ++m)
                out[i][j] += z[i][m] * yx[m][j];
            out[i][j] *= 16384;
        }
    return out;
}

// The key quaternion of an orientation track with this one Euler key.
Quat key_quat(std::int32_t yaw, std::int32_t pitch, std::int32_t roll) {
    Track t = make_orientation_track("o");
    t.keys.push_back(make_euler_key(0, yaw, pitch, roll));
    build_track(t);
    const TrackValue v = sample(t, 0, EvalMode::spline);
    return {v[0], v[1], v[2], v[3]};
}

} // namespace

TEST_CASE("rotation_from_quat: exact matrices of exact quaternions") {
    CHECK(rotation_from_quat(Quat{}) == identity_mat3());
    CHECK(rotation_from_quat(Quat{-16384, 0, 0, 0}) == identity_mat3());
    CHECK(rotation_from_quat(Quat{0, 0, 0, 0}) == identity_mat3());
    // A quarter turn about y: (cos 45, 0, sin 45, 0), 11585 = 16384 / sqrt 2 rounded.
    Mat3 y90;
    y90.m = {{{0, 0, 16384}, {0, 16384, 0}, {-16384, 0, 0}}};
    CHECK(rotation_from_quat(Quat{11585, 0, 11585, 0}) == y90);
    CHECK(rotation_from_quat(Quat{11585, 0, 11585, 0}) == rotation_xyz(0, kAngleTurn / 4, 0));
    // Half a turn about x.
    Mat3 x180;
    x180.m = {{{16384, 0, 0}, {0, -16384, 0}, {0, 0, -16384}}};
    CHECK(rotation_from_quat(Quat{0, 16384, 0, 0}) == x180);
    // Scaling the quaternion changes nothing (it is normalised by |q|^2).
    CHECK(rotation_from_quat(Quat{5, 0, 5, 0}) == y90);
}

TEST_CASE("the same rotation written a turn apart gives the same key up to sign") {
    Rng rng{7};
    for (int i = 0; i < 2000; ++i) {
        // Keys are limited to +-360 degrees: yaw in [-360, 0] and that plus a turn.
        const std::int32_t yaw = rng.range(-65536, 0), pitch = rng.range(-65536, 65536),
                           roll = rng.range(-65536, 65536);
        const Quat a = key_quat(yaw, pitch, roll), b = key_quat(yaw + 65536, pitch, roll);
        CHECK(b == Quat{-a.w, -a.x, -a.y, -a.z});
        CHECK(rotation_from_quat(a) == rotation_from_quat(b));
    }
}

TEST_CASE("euler keys give the engine's euler rotation to 1 LSB at every key") {
    Rng rng{42};
    int worst_pair = 0;
    double worst_quat = 0, worst_euler = 0;
    int within_one = 0, total = 0;
    for (int i = 0; i < 5000; ++i) {
        const std::int32_t yaw = rng.range(-65536, 65536), pitch = rng.range(-65536, 65536),
                           roll = rng.range(-65536, 65536);
        const Mat3 q = rotation_from_quat(key_quat(yaw, pitch, roll));
        const Mat3 e = rotation_xyz(pitch, yaw, roll);
        const auto x = exact(pitch, yaw, roll);
        int pair = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                pair = std::max(pair, std::abs(q.m[r][c] - e.m[r][c]));
                worst_quat = std::fmax(worst_quat, std::fabs(q.m[r][c] - x[r][c]));
                worst_euler = std::fmax(worst_euler, std::fabs(e.m[r][c] - x[r][c]));
            }
        worst_pair = std::max(worst_pair, pair);
        within_one += pair <= 1;
        ++total;
    }
    // The Euler path rounds once from Q30 (0.5 LSB plus the CORDIC's 2^-25);
    // an Euler key is the Q14 quaternion whose matrix is nearest it (1 LSB at
    // most; rounding each component alone would give 2 at about 4% of keys).
    CHECK(worst_euler <= 0.5 + 1.0 / 512);
    CHECK(worst_quat <= 1.5 + 1.0 / 512);
    CHECK(worst_pair <= 1);
    CHECK(within_one == total);
    MESSAGE("euler keys: quaternion path within "
            << worst_quat << " LSB of exact, euler path within " << worst_euler
            << ", the two within " << worst_pair << " (1 LSB or less at " << within_one << " of "
            << total << " keys)");
}
