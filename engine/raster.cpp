// The triangle rasterizer. Coverage is the exact set of pixel centres that
// pass three integer edge tests; per row, each edge's bound is stepped by an
// integer DDA (quotient and remainder), so a row costs a few adds and the
// span loop only interpolates and writes. Interpolated values are planes in
// one array, and a span loop is instantiated per set of planes it uses.
#include "engine/raster.hpp"

#include "engine/fixed_math.hpp"
#include "engine/light.hpp"

#include <algorithm>
#include <utility>

namespace knot {

RasterTarget raster_target(Framebuffer& fb, int height) {
    return {fb.color.data(), fb.depth.data(), kScreenW, std::clamp(height, 0, kScreenH), kScreenW};
}

namespace {

using i64 = std::int64_t;
constexpr i64 kS = kSubpixel;
constexpr i64 kHalf = kS / 2;

// ---- Edges and the fill convention --------------------------------------

// Edge p->q of a front-facing (clockwise on screen) triangle has the interior
// on its right: E(i, j) = dx (16 j + 8 - py) - dy (16 i + 8 - px) >= 0. A
// centre exactly on the edge (E == 0) is inside only for a left edge (going
// up) or a top edge (horizontal, going right).
struct Edge {
    i64 dx, dy;
    i64 c; // E(0, 0) plus the fill-rule bias: inside iff c + 16 dx j - 16 dy i >= 0
};

// The fill convention, applied here and nowhere else: subtracting 1 from the
// constant of every edge that is neither left nor top turns "E > 0, or
// E == 0 on a top-left edge" into "E >= 0", for every edge alike (horizontal
// ones included: their constant bounds the rows instead of the columns).
constexpr i64 fill_rule_bias(i64 dx, i64 dy) {
    return (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
}

Edge make_edge(const RasterVertex& p, const RasterVertex& q) {
    Edge e;
    e.dx = i64{q.x} - p.x;
    e.dy = i64{q.y} - p.y;
    e.c = e.dx * (kHalf - p.y) - e.dy * (kHalf - p.x) + fill_rule_bias(e.dx, e.dy);
    return e;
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

// ---- Planes ---------------------------------------------------------------

// value(i, j) = v0 + (gx * (16 i + 8 - x0) + gy * (16 j + 8 - y0)) / 16, with
// gx, gy per pixel: a plane through the three vertex values.
struct Plane {
    // No initializers: the Setup of every triangle is not zeroed (rep stos).
    i64 v0, gx, gy;
};

// How a vertex value becomes a plane value: clamped to [lo, hi], given
// `frac` fraction bits and an offset. Where span_hi > 0 a span's first value
// is clamped to [0, span_hi] (depth: rounding must not leave the buffer's
// range). Shade and fog carry a half-level offset so rounding in the
// gradients never crosses a level (a pixel inside the triangle keeps a level
// between its vertices' levels), and need no clamp.
struct PlaneFormat {
    std::int32_t lo, hi;
    int frac;
    i64 offset, span_hi;
};

constexpr int kLevelFrac = 16;
constexpr i64 kLevelHalf = i64{1} << (kLevelFrac - 1);
constexpr std::array<PlaneFormat, kRasterPlanes> kPlaneFormats = {{
    {0, kMaxDepth, kDepthFracBits, 0, i64{kMaxDepth} << kDepthFracBits},
    {0, 255, kLevelFrac, kLevelHalf, 0},
    {0, kFactorOne, kLevelFrac, kLevelHalf, 0}, // fog: a Q8 weight
    // Texture coordinates come through texture_planes, never this table's conversion.
    {0, 0, 0, 0, 0},
    {0, 0, 0, 0, 0},
}};

// Steeper than this per pixel cannot happen between two pixels of one
// triangle; clamping keeps slivers' products inside 64 bits.
constexpr i64 kMaxGradient = i64{1} << 40;

// The three corners, wound clockwise, and their offsets from the first.
struct Corners {
    const RasterVertex* v[3];
    i64 d1x, d1y, d2x, d2y, det;
};

// The plane through values v0, v1, v2 at the three corners.
[[gnu::always_inline]] inline Plane plane_through(const Corners& k, i64 v0, i64 v1, i64 v2) {
    const i64 a1 = v1 - v0, a2 = v2 - v0;
    Plane p;
    p.v0 = v0;
    p.gx =
        std::clamp(floor_div((a1 * k.d2y - a2 * k.d1y) * kS, k.det), -kMaxGradient, kMaxGradient);
    p.gy =
        std::clamp(floor_div((a2 * k.d1x - a1 * k.d2x) * kS, k.det), -kMaxGradient, kMaxGradient);
    return p;
}

template <int P> constexpr i64 plane_value(const RasterVertex* v) {
    constexpr PlaneFormat f = kPlaneFormats[P];
    return (i64{std::clamp(v->value[P], f.lo, f.hi)} << f.frac) + f.offset;
}

// Inlined with the plane known at compile time: its format folds into constants.
template <int P> [[gnu::always_inline]] inline Plane make_plane(const Corners& k) {
    return plane_through(k, plane_value<P>(k.v[0]), plane_value<P>(k.v[1]), plane_value<P>(k.v[2]));
}

// Texture coordinates: affine planes hold u in Q16 texels; perspective ones
// hold u * depth / 2^10 (u/z up to a constant; with |u| < 2^22 and depth
// <= 2^24 under 2^36), divided by the depth plane (1/z, 6 fraction bits)
// to give u * 2^8 again. A triangle's coordinates first move by whole
// repeats of the texture: the first corner's into [0, repeat), the others
// by the same amount (or the shortest way around, for periodic meshes) and
// at most 2^21 from it.
constexpr i64 kMaxUvSpread = i64{1} << 21;
constexpr i64 kAffineUvScale = i64{1} << 8; // Q8 texels to the affine planes' Q16
constexpr int kPerspectiveShift = 10;

// Calls f(std::integral_constant<int, k>) for every plane k in Mask, with k
// known at compile time, so the span loop's value array lives in registers.
template <unsigned Mask, class F, int... K>
inline void each_plane(F&& f, std::integer_sequence<int, K...>) {
    ((((Mask >> K) & 1u) ? f(std::integral_constant<int, K>{}) : void()), ...);
}
template <unsigned Mask, class F> inline void each_plane(F&& f) {
    each_plane<Mask>(f, std::make_integer_sequence<int, kRasterPlanes>{});
}

constexpr unsigned bit(int plane) {
    return 1u << plane;
}

// ---- Rows and spans -------------------------------------------------------

// Every triangle has one or two left edges (going up) and one or two right
// edges; with a horizontal edge, one of each plus kNoRightBound.
struct Setup {
    i64 x0, y0;
    int j_lo, j_hi;
    Bound left[2], right[2];
    int n_left, n_right;
    std::array<Plane, kRasterPlanes> plane;
};

void texture_planes(const RasterStyle& style, const Corners& k, Setup& s) {
    // The repeat is a power of two: whole repeats are a mask or an arithmetic
    // shift away, not a division (this saved 5-8% of the textured torus).
    const int repeat_log2 = style.texture->log2_size + 8;
    const i64 repeat = i64{1} << repeat_log2;
    for (int p : {int{plane_u}, int{plane_v}}) {
        i64 c[3];
        const i64 first = k.v[0]->value[static_cast<std::size_t>(p)];
        c[0] = first & (repeat - 1);
        for (int i = 1; i < 3; ++i) {
            i64 d = k.v[i]->value[static_cast<std::size_t>(p)] - first;
            if (style.uv_periodic) d -= ((d + repeat / 2) >> repeat_log2) * repeat;
            c[i] = c[0] + std::clamp(d, -kMaxUvSpread, kMaxUvSpread);
        }
        if (style.perspective) {
            for (int i = 0; i < 3; ++i)
                c[i] = c[i] * std::clamp(k.v[i]->value[plane_depth], 0, kMaxDepth) >>
                       kPerspectiveShift;
        } else {
            for (int i = 0; i < 3; ++i)
                c[i] *= kAffineUvScale;
        }
        s.plane[static_cast<std::size_t>(p)] = plane_through(k, c[0], c[1], c[2]);
    }
}

// What a span loop is instantiated for: the fill, the planes it steps, and
// whether it reads and writes the depth buffer.
struct Mode {
    RasterFill fill;
    unsigned planes; // bit(plane) of every plane in use
    bool z_test;
    bool perspective; // u and v planes are u/z, v/z, divided by the depth plane
};

constexpr bool textured(RasterFill f) {
    return f == RasterFill::texture || f == RasterFill::shademap;
}

// c * level / 256 per channel (level 0..256), truncated.
inline Pixel modulate(Pixel c, std::uint32_t level) {
    return ((((c & 0xFF00FFu) * level) >> 8) & 0xFF00FFu) |
           ((((c & 0xFF00u) * level) >> 8) & 0xFF00u);
}

// What the span loop reads of the style, copied into locals: the target's
// pixels may alias nothing here, but the compiler cannot know that.
struct Paint {
    Pixel flat, fog;
    const Pixel* ramp;
    const Pixel* texels;
    int log2;
    i64 mask;
};

inline Paint make_paint(const RasterStyle& style) {
    Paint p{style.flat_color, style.fog_color, style.ramp, nullptr, 0, 0};
    if (style.texture != nullptr) {
        p.texels = style.texture->texels.data();
        p.log2 = style.texture->log2_size;
        p.mask = style.texture->size() - 1;
    }
    return p;
}

// The colour of one pixel from the planes' values at it; (tu, tv) are the
// texture coordinates in Q16 texels.
template <Mode M> inline Pixel pixel_colour(const Paint& style, const i64* v, i64 tu, i64 tv) {
    Pixel colour = style.flat;
    if constexpr (M.fill == RasterFill::gouraud)
        colour = style.ramp[(v[plane_shade] >> kLevelFrac) & 255];
    if constexpr (textured(M.fill)) {
        colour =
            style.texels[(((tv >> 16) & style.mask) << style.log2) | ((tu >> 16) & style.mask)];
        if constexpr (M.fill == RasterFill::shademap) {
            const auto level = static_cast<std::uint32_t>((v[plane_shade] >> kLevelFrac) & 255);
            colour = modulate(colour, level + (level >> 7));
        }
    }
    if constexpr ((M.planes & bit(plane_fog)) != 0) {
        // The clamp only guards mix_q8's lanes; levels stay in 0..256.
        const auto w =
            static_cast<std::uint32_t>(std::clamp<i64>(v[plane_fog] >> kLevelFrac, 0, kFactorOne));
        colour = mix_q8(colour, style.fog, w);
    }
    return colour;
}

// u/z over 1/z as Q16 texels; the clamp only keeps a sliver's clamped
// gradients from overflowing the product.
inline i64 perspective_divide(i64 uz, i64 w) {
    constexpr i64 kLimit = i64{1} << 38;
    // uz = u * depth / 2^10 (u in Q8 texels), w = depth * 2^6: Q16 u is uz * 2^24 / w.
    return std::clamp(uz, -kLimit, kLimit) * (i64{1} << 24) / std::max<i64>(w, 1);
}

// Pixels lo..hi of row j.
template <Mode M>
inline void fill_span(const RasterTarget& t, const Paint& style, const Setup& s, int j, int lo,
                      int hi) {
    // Perspective u/z and v/z are stepped once per kPerspectiveSpan pixels,
    // everything else once per pixel.
    constexpr unsigned kUv = bit(plane_u) | bit(plane_v);
    constexpr unsigned kPerPixel = M.perspective ? M.planes & ~kUv : M.planes;
    const i64 oy = kS * j + kHalf - s.y0;
    const i64 ox = kS * lo + kHalf - s.x0;
    Pixel* crow = t.color + static_cast<i64>(j) * t.stride;
    std::int32_t* drow = M.z_test ? t.depth + static_cast<i64>(j) * t.stride : nullptr;
    i64 v[kRasterPlanes] = {};
    i64 g[kRasterPlanes] = {};
    each_plane<M.planes>([&](auto k) {
        const Plane& p = s.plane[k];
        v[k] = p.v0 + ((p.gx * ox + p.gy * oy) >> kSubpixelBits);
        if constexpr (kPlaneFormats[k].span_hi > 0)
            v[k] = std::clamp<i64>(v[k], 0, kPlaneFormats[k].span_hi);
        g[k] = p.gx;
    });
    auto pixel = [&](int x, i64 tu, i64 tv) {
        const Pixel colour = pixel_colour<M>(style, v, tu, tv);
        if constexpr (M.z_test) {
            // Selects rather than a branch: whether a pixel passes is data.
            const std::int32_t old = drow[x];
            const bool pass = v[plane_depth] > old;
            drow[x] = pass ? static_cast<std::int32_t>(v[plane_depth]) : old;
            crow[x] = pass ? colour : crow[x];
        } else {
            crow[x] = colour;
        }
        each_plane<kPerPixel>([&](auto k) { v[k] += g[k]; });
    };
    if constexpr (!M.perspective) {
        for (int x = lo; x <= hi; ++x)
            pixel(x, v[plane_u], v[plane_v]);
    } else {
        // Exact u, v at the span's first pixel and every kPerspectiveSpan
        // pixels after it (or its last pixel), linear steps in between.
        i64 uz = v[plane_u], vz = v[plane_v], w = v[plane_depth];
        i64 u0 = perspective_divide(uz, w), t0 = perspective_divide(vz, w);
        int x = lo;
        for (;;) {
            const int rest = hi - x; // pixels after x
            const int n = std::min(rest, kPerspectiveSpan);
            i64 u1 = u0, t1 = t0, du = 0, dt = 0;
            if (n > 0) {
                uz += n * g[plane_u];
                vz += n * g[plane_v];
                w += n * g[plane_depth];
                u1 = perspective_divide(uz, w);
                t1 = perspective_divide(vz, w);
                if (n == kPerspectiveSpan) {
                    du = (u1 - u0) >> kPerspectiveSpanLog2;
                    dt = (t1 - t0) >> kPerspectiveSpanLog2;
                } else {
                    du = (u1 - u0) / n;
                    dt = (t1 - t0) / n;
                }
            }
            if (n < kPerspectiveSpan) { // the last piece, its end pixel included
                for (int k = 0; k <= n; ++k, ++x, u0 += du, t0 += dt)
                    pixel(x, u0, t0);
                break;
            }
            for (int k = 0; k < n; ++k, ++x, u0 += du, t0 += dt)
                pixel(x, u0, t0);
            u0 = u1;
            t0 = t1;
        }
    }
}

template <bool TwoLeft, Mode M>
void fill_rows(const RasterTarget& t, const RasterStyle& rs, const Setup& s) {
    const i64 x_max = t.width - 1;
    const Paint style = make_paint(rs);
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
        fill_span<M>(t, style, s, j, static_cast<int>(lo), static_cast<int>(hi));
    }
}

// The planes a fill reads besides depth and fog.
constexpr unsigned fill_planes(RasterFill f, bool perspective) {
    unsigned p = 0;
    if (f == RasterFill::gouraud || f == RasterFill::shademap) p |= bit(plane_shade);
    if (textured(f)) p |= bit(plane_u) | bit(plane_v) | (perspective ? bit(plane_depth) : 0u);
    return p;
}

template <RasterFill Fill, unsigned Extra = 0, bool Perspective = false>
void dispatch(bool two_left, bool depth, const RasterTarget& t, const RasterStyle& style,
              const Setup& s) {
    constexpr unsigned kPlanes = fill_planes(Fill, Perspective) | Extra;
    constexpr Mode kZ{Fill, kPlanes | bit(plane_depth), true, Perspective};
    constexpr Mode kNoZ{Fill, kPlanes, false, Perspective};
    if (two_left) {
        depth ? fill_rows<true, kZ>(t, style, s) : fill_rows<true, kNoZ>(t, style, s);
    } else {
        depth ? fill_rows<false, kZ>(t, style, s) : fill_rows<false, kNoZ>(t, style, s);
    }
}

// Out of line: inlined into raster_triangle beside the unfogged loops, the
// fogged ones cost the fog-free torus bench a few percent (register pressure).
template <RasterFill Fill>
[[gnu::noinline]] void dispatch_fog(bool two_left, bool depth, const RasterTarget& t,
                                    const RasterStyle& style, const Setup& s) {
    dispatch<Fill, bit(plane_fog)>(two_left, depth, t, style, s);
}

// Textured fills, out of line for the same reason.
template <RasterFill Fill>
[[gnu::noinline]] void dispatch_textured(bool two_left, bool depth, bool fog, bool perspective,
                                         const RasterTarget& t, const RasterStyle& style,
                                         const Setup& s) {
    if (perspective)
        fog ? dispatch<Fill, bit(plane_fog), true>(two_left, depth, t, style, s)
            : dispatch<Fill, 0, true>(two_left, depth, t, style, s);
    else
        fog ? dispatch<Fill, bit(plane_fog), false>(two_left, depth, t, style, s)
            : dispatch<Fill, 0, false>(two_left, depth, t, style, s);
}

// ---- Triangle setup -------------------------------------------------------

bool in_range(const RasterVertex& v) {
    constexpr auto span = 2 * static_cast<std::uint32_t>(kMaxRasterCoord);
    return static_cast<std::uint32_t>(v.x) + static_cast<std::uint32_t>(kMaxRasterCoord) <= span &&
           static_cast<std::uint32_t>(v.y) + static_cast<std::uint32_t>(kMaxRasterCoord) <= span;
}

// The rows whose centres lie within the corners' y range and on the inner
// side of any horizontal edge; false when there are none on the target.
bool setup_rows(const RasterTarget& t, const Corners& k, const Edge (&edges)[3], Setup& s) {
    const i64 y_min = std::min({i64{k.v[0]->y}, i64{k.v[1]->y}, i64{k.v[2]->y}});
    const i64 y_max = std::max({i64{k.v[0]->y}, i64{k.v[1]->y}, i64{k.v[2]->y}});
    i64 j_lo = floor_div(y_min - kHalf + kS - 1, kS);
    i64 j_hi = floor_div(y_max - kHalf, kS);
    for (const Edge& e : edges) {
        if (e.dy != 0) continue;
        // Inside iff c + 16 dx j >= 0.
        if (e.dx > 0)
            j_lo = std::max(j_lo, floor_div(-e.c + kS * e.dx - 1, kS * e.dx));
        else
            j_hi = std::min(j_hi, floor_div(e.c, -kS * e.dx));
    }
    j_lo = std::max<i64>(j_lo, 0);
    j_hi = std::min<i64>(j_hi, t.height - 1);
    if (j_lo > j_hi) return false;
    s.j_lo = static_cast<int>(j_lo);
    s.j_hi = static_cast<int>(j_hi);
    return true;
}

// Each sloped edge bounds the columns of every row from s.j_lo on.
void setup_bounds(const Edge (&edges)[3], Setup& s) {
    s.n_left = s.n_right = 0;
    for (const Edge& e : edges) {
        if (e.dy == 0) continue;
        // At row j: inside iff n(j) - 16 dy i >= 0 with n(j) = c + 16 dx j.
        const i64 n = e.c + kS * e.dx * s.j_lo;
        if (e.dy < 0) {
            const i64 d = -e.dy * kS; // i >= ceil(-n / d)
            s.left[s.n_left++] = make_bound(-n + d - 1, -e.dx * kS, d);
        } else {
            const i64 d = e.dy * kS; // i <= floor(n / d)
            s.right[s.n_right++] = make_bound(n, e.dx * kS, d);
        }
    }
    if (s.n_right == 1 && s.n_left == 1) s.right[s.n_right++] = kNoRightBound;
}

void draw_rows(const RasterTarget& t, const RasterStyle& style, const Setup& s, bool fog) {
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
    case RasterFill::texture:
        dispatch_textured<RasterFill::texture>(two_left, style.depth_test, fog, style.perspective,
                                               t, style, s);
        break;
    case RasterFill::shademap:
        dispatch_textured<RasterFill::shademap>(two_left, style.depth_test, fog, style.perspective,
                                                t, style, s);
        break;
    }
}

} // namespace

bool raster_triangle(const RasterTarget& t, const RasterStyle& style, const RasterVertex& a,
                     const RasterVertex& b, const RasterVertex& c) {
    if (!in_range(a) || !in_range(b) || !in_range(c)) return false;
    i64 det = signed_area2(a, b, c);
    if (det == 0 || (det < 0 && style.cull_back)) return false;
    if (t.width <= 0 || t.height <= 0) return false;
    if (style.fill == RasterFill::gouraud && style.ramp == nullptr) return false;
    if (textured(style.fill) && style.texture == nullptr) return false;
    if (style.depth_test && t.depth == nullptr) return false;
    Corners k{{&a, &b, &c}, 0, 0, 0, 0, det};
    if (det < 0) {
        std::swap(k.v[1], k.v[2]);
        k.det = -det;
    }

    const Edge edges[3] = {make_edge(*k.v[0], *k.v[1]), make_edge(*k.v[1], *k.v[2]),
                           make_edge(*k.v[2], *k.v[0])};
    Setup s;
    s.x0 = a.x;
    s.y0 = a.y;
    if (!setup_rows(t, k, edges, s)) return true;
    setup_bounds(edges, s);

    k.d1x = i64{k.v[1]->x} - a.x;
    k.d1y = i64{k.v[1]->y} - a.y;
    k.d2x = i64{k.v[2]->x} - a.x;
    k.d2y = i64{k.v[2]->y} - a.y;
    const bool fog = style.fog;
    const bool tex = textured(style.fill);
    if (style.depth_test || (tex && style.perspective))
        s.plane[plane_depth] = make_plane<plane_depth>(k);
    if (style.fill == RasterFill::gouraud || style.fill == RasterFill::shademap)
        s.plane[plane_shade] = make_plane<plane_shade>(k);
    if (fog) s.plane[plane_fog] = make_plane<plane_fog>(k);
    if (tex) texture_planes(style, k, s);
    draw_rows(t, style, s, fog);
    return true;
}

} // namespace knot
