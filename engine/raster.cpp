// The triangle rasterizer. Coverage is the exact set of pixel centres that
// pass three integer edge tests; per row, each edge's bound is stepped by an
// integer DDA (quotient and remainder), so a row costs a few adds and the
// span loop only interpolates and writes.
#include "engine/raster.hpp"

#include "engine/fixed_math.hpp"
#include "engine/light.hpp"

#include <algorithm>

namespace knot {

RasterTarget raster_target(Framebuffer& fb, int height) {
    return {fb.color.data(), fb.depth.data(), kScreenW, std::clamp(height, 0, kScreenH), kScreenW};
}

namespace {

using i64 = std::int64_t;
constexpr i64 kS = kSubpixel;
constexpr i64 kHalf = kS / 2;

// Interpolants carry fraction bits: depth kDepthFracBits, shade and fog 16
// with a half-level offset so rounding in the gradients never crosses a level
// (a pixel inside the triangle keeps a level between its vertices' levels).
constexpr int kShadeFrac = 16;
constexpr i64 kShadeHalf = i64{1} << (kShadeFrac - 1);
constexpr i64 kDepthLimit = i64{kMaxDepth} << kDepthFracBits;
// Steeper than this per pixel cannot happen between two pixels of one
// triangle; clamping keeps slivers' products inside 64 bits.
constexpr i64 kMaxGradient = i64{1} << 40;

// The fill convention, applied here and nowhere else. Edge a->b of a
// front-facing (clockwise on screen) triangle has the interior on its
// right; a pixel centre exactly on the edge is inside only for a left edge
// (going up) or a top edge (horizontal, going right). Adding the bias to the
// edge function turns "E > 0, or E == 0 on a top-left edge" into "E >= 0".
constexpr i64 edge_bias(i64 dx, i64 dy) {
    return (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
}

// floor(n(j) / d) for n(j) = n0 + j * dn, stepped one row at a time exactly.
struct Bound {
    i64 q, r, qs, rs, d;
};

// Branch-free: whether the remainder carries is data, not a pattern the
// branch predictor can learn.
inline void step(Bound& b) {
    b.q += b.qs;
    b.r += b.rs;
    const i64 carry = b.r >= b.d;
    b.q += carry;
    b.r -= b.d & -carry;
}

// A right bound that never binds, for triangles with a horizontal edge.
constexpr Bound kNoRightBound{i64{1} << 40, 0, 0, 0, 1};

Bound make_bound(i64 n0, i64 dn, i64 d) {
    Bound b;
    b.d = d;
    b.q = floor_div(n0, d);
    b.r = n0 - b.q * d;
    b.qs = floor_div(dn, d);
    b.rs = dn - b.qs * d;
    return b;
}

// value(i, j) = v0 + (gx * (16 i + 8 - x0) + gy * (16 j + 8 - y0)) / 16, with
// gx, gy per pixel: a plane through the three vertex values.
struct Plane {
    i64 v0 = 0, gx = 0, gy = 0;
};

Plane make_plane(i64 v0, i64 v1, i64 v2, i64 d1x, i64 d1y, i64 d2x, i64 d2y, i64 det) {
    const i64 a1 = v1 - v0, a2 = v2 - v0;
    Plane p;
    p.v0 = v0;
    p.gx = std::clamp(floor_div((a1 * d2y - a2 * d1y) * kS, det), -kMaxGradient, kMaxGradient);
    p.gy = std::clamp(floor_div((a2 * d1x - a1 * d2x) * kS, det), -kMaxGradient, kMaxGradient);
    return p;
}

// Every triangle has one or two left edges (going up) and one or two right
// edges; with a horizontal edge, one of each plus kNoRightBound.
struct Setup {
    i64 x0, y0;
    int j_lo, j_hi;
    Bound left[2], right[2];
    int n_left, n_right;
    Plane depth, shade, fog;
};

template <bool TwoLeft, RasterFill Fill, bool Depth, bool Fog>
void fill_rows(const RasterTarget& t, const RasterStyle& style, const Setup& s) {
    const i64 x_max = t.width - 1;
    const Pixel flat = style.flat_color;
    const Pixel* ramp = style.ramp;
    const Pixel fog_color = style.fog_color;
    // Locals, not the Setup's arrays, so the bounds live in registers.
    Bound l0 = s.left[0], l1 = s.left[TwoLeft ? 1 : 0];
    Bound r0 = s.right[0], r1 = TwoLeft ? s.right[0] : s.right[1];
    for (int j = s.j_lo; j <= s.j_hi; ++j) {
        i64 lo = l0.q;
        i64 hi = r0.q;
        if constexpr (TwoLeft) {
            lo = std::max(lo, l1.q);
            step(l1);
        } else {
            hi = std::min(hi, r1.q);
            step(r1);
        }
        step(l0);
        step(r0);
        lo = std::max<i64>(lo, 0);
        hi = std::min(hi, x_max);
        if (lo > hi) continue;

        const i64 oy = kS * j + kHalf - s.y0;
        const i64 ox = kS * lo + kHalf - s.x0;
        Pixel* crow = t.color + static_cast<i64>(j) * t.stride;
        std::int32_t* drow = Depth ? t.depth + static_cast<i64>(j) * t.stride : nullptr;
        i64 z = 0, gz = 0;
        if constexpr (Depth) {
            z = std::clamp(s.depth.v0 + ((s.depth.gx * ox + s.depth.gy * oy) >> kSubpixelBits),
                           i64{0}, kDepthLimit);
            gz = s.depth.gx;
        }
        i64 c = 0, gc = 0;
        if constexpr (Fill == RasterFill::gouraud) {
            c = s.shade.v0 + ((s.shade.gx * ox + s.shade.gy * oy) >> kSubpixelBits);
            gc = s.shade.gx;
        }
        i64 f = 0, gf = 0;
        if constexpr (Fog) {
            f = s.fog.v0 + ((s.fog.gx * ox + s.fog.gy * oy) >> kSubpixelBits);
            gf = s.fog.gx;
        }
        const int x_end = static_cast<int>(hi);
        for (int x = static_cast<int>(lo); x <= x_end; ++x) {
            Pixel colour = flat;
            if constexpr (Fill == RasterFill::gouraud) colour = ramp[(c >> kShadeFrac) & 255];
            if constexpr (Fog) {
                // The clamp only guards mix_q8's lanes; levels stay in 0..256.
                const auto w = static_cast<std::uint32_t>(std::clamp<i64>(f >> kShadeFrac, 0, 256));
                colour = mix_q8(colour, fog_color, w);
                f += gf;
            }
            if constexpr (Depth) {
                if (z > drow[x]) {
                    drow[x] = static_cast<std::int32_t>(z);
                    if constexpr (Fill == RasterFill::count)
                        crow[x] += 1;
                    else
                        crow[x] = colour;
                }
                z += gz;
            } else {
                if constexpr (Fill == RasterFill::count)
                    crow[x] += 1;
                else
                    crow[x] = colour;
            }
            if constexpr (Fill == RasterFill::gouraud) c += gc;
        }
    }
}

template <RasterFill Fill, bool Fog = false>
void dispatch(bool two_left, bool depth, const RasterTarget& t, const RasterStyle& style,
              const Setup& s) {
    if (two_left) {
        depth ? fill_rows<true, Fill, true, Fog>(t, style, s)
              : fill_rows<true, Fill, false, Fog>(t, style, s);
    } else {
        depth ? fill_rows<false, Fill, true, Fog>(t, style, s)
              : fill_rows<false, Fill, false, Fog>(t, style, s);
    }
}

// Out of line: inlined into raster_triangle beside the unfogged loops, the
// fogged ones cost the fog-free torus bench a few percent (register pressure).
template <RasterFill Fill>
[[gnu::noinline]] void dispatch_fog(bool two_left, bool depth, const RasterTarget& t,
                                    const RasterStyle& style, const Setup& s) {
    dispatch<Fill, true>(two_left, depth, t, style, s);
}

bool in_range(const RasterVertex& v) {
    constexpr auto span = 2 * static_cast<std::uint32_t>(kMaxRasterCoord);
    return static_cast<std::uint32_t>(v.x) + static_cast<std::uint32_t>(kMaxRasterCoord) <= span &&
           static_cast<std::uint32_t>(v.y) + static_cast<std::uint32_t>(kMaxRasterCoord) <= span;
}

} // namespace

bool raster_triangle(const RasterTarget& t, const RasterStyle& style, const RasterVertex& a,
                     const RasterVertex& b_in, const RasterVertex& c_in) {
    if (!in_range(a) || !in_range(b_in) || !in_range(c_in)) return false;
    i64 det = signed_area2(a, b_in, c_in);
    if (det == 0 || (det < 0 && style.cull_back)) return false;
    if (t.width <= 0 || t.height <= 0) return false;
    if (style.fill == RasterFill::gouraud && style.ramp == nullptr) return false;
    if (style.depth_test && t.depth == nullptr) return false;
    const RasterVertex* v1 = &b_in;
    const RasterVertex* v2 = &c_in;
    if (det < 0) {
        std::swap(v1, v2);
        det = -det;
    }
    const RasterVertex* v[3] = {&a, v1, v2};

    Setup s;
    s.n_left = s.n_right = 0;
    s.x0 = a.x;
    s.y0 = a.y;
    const i64 y_min = std::min({i64{a.y}, i64{v1->y}, i64{v2->y}});
    const i64 y_max = std::max({i64{a.y}, i64{v1->y}, i64{v2->y}});
    i64 j_lo = floor_div(y_min - kHalf + kS - 1, kS);
    i64 j_hi = floor_div(y_max - kHalf, kS);
    for (int e = 0; e < 3; ++e) {
        const RasterVertex& p = *v[e];
        const RasterVertex& q = *v[(e + 1) % 3];
        if (p.y != q.y) continue;
        // A horizontal edge limits rows only: a top edge keeps the row through
        // it, a bottom edge does not.
        if (q.x > p.x)
            j_lo = std::max(j_lo, floor_div(p.y - kHalf + kS - 1, kS));
        else
            j_hi = std::min(j_hi, floor_div(p.y - 1 - kHalf, kS));
    }
    j_lo = std::max<i64>(j_lo, 0);
    j_hi = std::min<i64>(j_hi, t.height - 1);
    if (j_lo > j_hi) return true;
    s.j_lo = static_cast<int>(j_lo);
    s.j_hi = static_cast<int>(j_hi);

    const i64 yc = kS * j_lo + kHalf;
    for (int e = 0; e < 3; ++e) {
        const RasterVertex& p = *v[e];
        const RasterVertex& q = *v[(e + 1) % 3];
        const i64 dx = i64{q.x} - p.x;
        const i64 dy = i64{q.y} - p.y;
        if (dy == 0) continue;
        // E(i, j) = dx (16 j + 8 - py) - dy (16 i + 8 - px); inside iff E + bias >= 0.
        const i64 bias = edge_bias(dx, dy);
        const i64 ey = dx * (yc - p.y);
        if (dy < 0) {
            const i64 d = -dy * kS; // i >= ceil(m / d)
            const i64 m = -bias - ey + dy * (kHalf - p.x);
            s.left[s.n_left++] = make_bound(m + d - 1, -dx * kS, d);
        } else {
            const i64 d = dy * kS; // i <= floor(m / d)
            const i64 m = ey + bias - dy * (kHalf - p.x);
            s.right[s.n_right++] = make_bound(m, dx * kS, d);
        }
    }

    const i64 d1x = i64{v1->x} - a.x, d1y = i64{v1->y} - a.y;
    const i64 d2x = i64{v2->x} - a.x, d2y = i64{v2->y} - a.y;
    if (style.depth_test) {
        auto dz = [](const RasterVertex& p) {
            return i64{std::clamp(p.depth, 0, kMaxDepth)} << kDepthFracBits;
        };
        s.depth = make_plane(dz(a), dz(*v1), dz(*v2), d1x, d1y, d2x, d2y, det);
    }
    if (style.fill == RasterFill::gouraud) {
        auto sh = [](const RasterVertex& p) {
            return (i64{std::clamp(p.shade, 0, 255)} << kShadeFrac) + kShadeHalf;
        };
        s.shade = make_plane(sh(a), sh(*v1), sh(*v2), d1x, d1y, d2x, d2y, det);
    }
    const bool fog = style.fog && style.fill != RasterFill::count;
    if (fog) {
        auto fw = [](const RasterVertex& p) {
            return (i64{std::clamp(p.fog, 0, 256)} << kShadeFrac) + kShadeHalf;
        };
        s.fog = make_plane(fw(a), fw(*v1), fw(*v2), d1x, d1y, d2x, d2y, det);
    }

    if (s.n_right == 1 && s.n_left == 1) s.right[s.n_right++] = kNoRightBound;
    const bool two_left = s.n_left == 2;
    switch (style.fill) {
    case RasterFill::flat:
        fog ? dispatch_fog<RasterFill::flat>(two_left, style.depth_test, t, style, s)
            : dispatch<RasterFill::flat>(two_left, style.depth_test, t, style, s);
        break;
    case RasterFill::gouraud:
        fog ? dispatch_fog<RasterFill::gouraud>(two_left, style.depth_test, t, style, s)
            : dispatch<RasterFill::gouraud>(two_left, style.depth_test, t, style, s);
        break;
    case RasterFill::count:
        dispatch<RasterFill::count>(two_left, style.depth_test, t, style, s);
        break;
    }
    return true;
}

} // namespace knot
