// Sutherland-Hodgman clipping in integer camera space. A new corner is
// interpolated with a Q16 parameter; the near-plane cut pins z exactly.
#include "engine/clip.hpp"

#include <algorithm>

namespace knot {

namespace {

constexpr int kTBits = 16;

// d0 >= 0 > d1: the Q16 fraction d0 / (d0 - d1) of the way from 0 to 1.
std::int64_t cut_fraction(std::int64_t d0, std::int64_t d1) {
    std::int64_t den = d0 - d1;
    // Both sides shrink together until d0 << 16 cannot overflow.
    while (den >= (std::int64_t{1} << 46)) {
        d0 >>= 1;
        den >>= 1;
    }
    return std::clamp<std::int64_t>((d0 << kTBits) / den, 0, std::int64_t{1} << kTBits);
}

std::int32_t lerp(std::int32_t a, std::int32_t b, std::int64_t t) {
    return static_cast<std::int32_t>(a + ((std::int64_t{b} - a) * t >> kTBits));
}

ClipVertex cut(const View& view, const ClipVertex& a, const ClipVertex& b, std::int64_t da,
               std::int64_t db, int plane) {
    const std::int64_t t = cut_fraction(da, db);
    ClipVertex r;
    r.p = {lerp(a.p.x, b.p.x, t), lerp(a.p.y, b.p.y, t), lerp(a.p.z, b.p.z, t)};
    for (std::size_t k = 0; k < r.value.size(); ++k)
        r.value[k] = lerp(a.value[k], b.value[k], t);
    // Rounding must not leave the new corner behind the near plane.
    if (plane == 0) r.p.z = std::max(r.p.z, view.near_plane);
    return r;
}

} // namespace

ClipPolygon clip_triangle(const View& view, const ClipVertex& a, const ClipVertex& b,
                          const ClipVertex& c, std::uint8_t planes) {
    ClipPolygon poly;
    poly.v[0] = a;
    poly.v[1] = b;
    poly.v[2] = c;
    poly.count = 3;
    for (int plane = 0; plane < kClipPlanes && poly.count >= 3; ++plane) {
        if (!(planes & (1u << plane))) continue;
        ClipPolygon next;
        for (int i = 0; i < poly.count; ++i) {
            const ClipVertex& p = poly.v[static_cast<std::size_t>(i)];
            const ClipVertex& q = poly.v[static_cast<std::size_t>((i + 1) % poly.count)];
            const std::int64_t dp = clip_distance(view, p.p, plane);
            const std::int64_t dq = clip_distance(view, q.p, plane);
            if (dp >= 0) next.v[static_cast<std::size_t>(next.count++)] = p;
            if ((dp >= 0) != (dq >= 0)) {
                next.v[static_cast<std::size_t>(next.count++)] =
                    dp >= 0 ? cut(view, p, q, dp, dq, plane) : cut(view, q, p, dq, dp, plane);
            }
        }
        poly = next;
    }
    return poly;
}

} // namespace knot
