// Rotation matrices from Euler angles and quaternions (see rotation.hpp).
#include "splines/rotation.hpp"

#include "splines/rounding.hpp"

#include <algorithm>

namespace knot {

namespace {

constexpr int kRotShift = 14;
constexpr std::int64_t kRotOne = std::int64_t{1} << kRotShift;
static_assert(kRotShift == kQuatShift);

// round(a * b / 2^30) of two Q30 numbers of magnitude <= 1 (product < 2^61).
std::int64_t mul_wide(std::int64_t a, std::int64_t b) {
    return (a * b + (std::int64_t{1} << (kWideShift - 1))) >> kWideShift;
}

// A binary angle reduced to one turn, [-32768, 32768), so the CORDIC stays in range.
SinCos sincos_binary(std::int64_t a) {
    std::int64_t r = a % 65536;
    if (r >= 32768) r -= 65536;
    if (r < -32768) r += 65536;
    return cordic_sincos(fine_from_binary(r));
}

int max_difference(const RotationRows& a, const RotationRows& b, int& sum) {
    int worst = 0;
    sum = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] -
                                   b[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]);
            worst = std::max(worst, d);
            sum += d;
        }
    return worst;
}

} // namespace

RotationRows euler_rotation(std::int64_t rx, std::int64_t ry, std::int64_t rz) {
    const SinCos x = sincos_binary(rx), y = sincos_binary(ry), z = sincos_binary(rz);
    const std::int64_t sx = x.sin, cx = x.cos, sy = y.sin, cy = y.cos, sz = z.sin, cz = z.cos;
    const std::int64_t czsy = mul_wide(cz, sy), szsy = mul_wide(sz, sy);
    const std::int64_t e[3][3] = {{mul_wide(cz, cy), mul_wide(czsy, sx) - mul_wide(sz, cx),
                                   mul_wide(czsy, cx) + mul_wide(sz, sx)},
                                  {mul_wide(sz, cy), mul_wide(szsy, sx) + mul_wide(cz, cx),
                                   mul_wide(szsy, cx) - mul_wide(cz, sx)},
                                  {-sy, mul_wide(cy, sx), mul_wide(cy, cx)}};
    RotationRows m{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = static_cast<std::int32_t>(
                floor_div(e[r][c] + (std::int64_t{1} << (kWideShift - kRotShift - 1)),
                          std::int64_t{1} << (kWideShift - kRotShift)));
    return m;
}

RotationRows quat_rotation(const Quat& q) {
    const std::int64_t w = q.w, x = q.x, y = q.y, z = q.z;
    const std::int64_t n2 = w * w + x * x + y * y + z * z; // ~2^28
    if (n2 == 0)
        return {{{static_cast<std::int32_t>(kRotOne), 0, 0},
                 {0, static_cast<std::int32_t>(kRotOne), 0},
                 {0, 0, static_cast<std::int32_t>(kRotOne)}}};
    // entry = round(kRotOne * num / n2), num the classic formula times |q|^2.
    const auto e = [n2](std::int64_t num) {
        return static_cast<std::int32_t>(floor_div(2 * num * kRotOne + n2, 2 * n2));
    };
    return {{{e(n2 - 2 * (y * y + z * z)), e(2 * (x * y - w * z)), e(2 * (x * z + w * y))},
             {e(2 * (x * y + w * z)), e(n2 - 2 * (x * x + z * z)), e(2 * (y * z - w * x))},
             {e(2 * (x * z - w * y)), e(2 * (y * z + w * x)), e(n2 - 2 * (x * x + y * y))}}};
}

Quat euler_key_quat(std::int64_t yaw, std::int64_t pitch, std::int64_t roll) {
    Quat near = narrow(quat_from_euler(yaw, pitch, roll));
    const RotationRows target = euler_rotation(pitch, yaw, roll);
    int near_sum = 0;
    if (max_difference(quat_rotation(near), target, near_sum) <= 1) return near;
    // Search from the hemisphere with w >= 0 (first non-zero component positive)
    // so that q and -q, the same rotation, give the same key up to sign.
    const bool flip =
        near.w < 0 ||
        (near.w == 0 &&
         (near.x < 0 || (near.x == 0 && (near.y < 0 || (near.y == 0 && near.z < 0)))));
    if (flip) near = {-near.w, -near.x, -near.y, -near.z};
    // |q|^2 within (1 +- 2^-12)^2 = 1 +- 2^-11 + 2^-24; in Q28, 2^28 +- 2^17 + 16.
    constexpr std::int64_t kOne2 = std::int64_t{1} << (2 * kQuatShift);
    constexpr std::int64_t kSlack = std::int64_t{1} << (2 * kQuatShift - 11);
    constexpr std::int64_t kLow = kOne2 - kSlack + 16, kHigh = kOne2 + kSlack;
    Quat best = near;
    int best_max = 1 << 30, best_sum = 1 << 30, best_moved = 5;
    for (int dw = -1; dw <= 1; ++dw)
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const Quat c{near.w + dw, near.x + dx, near.y + dy, near.z + dz};
                    const std::int64_t n2 = std::int64_t{c.w} * c.w + std::int64_t{c.x} * c.x +
                                            std::int64_t{c.y} * c.y + std::int64_t{c.z} * c.z;
                    if (n2 < kLow || n2 > kHigh) continue;
                    int sum = 0;
                    const int worst = max_difference(quat_rotation(c), target, sum);
                    const int moved = std::abs(dw) + std::abs(dx) + std::abs(dy) + std::abs(dz);
                    if (worst < best_max ||
                        (worst == best_max &&
                         (sum < best_sum || (sum == best_sum && moved < best_moved))))
                        best = c, best_max = worst, best_sum = sum, best_moved = moved;
                }
    return flip ? Quat{-best.w, -best.x, -best.y, -best.z} : best;
}

} // namespace knot
