// Cubic Hermite and Bezier segments in int16 fixed point: the article's
// spl_init_matrix_* (basis computed once) and spl_calc_spline_value, done right.
#pragma once

#include "splines/fixed.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace knot {

// hermite and bezier segments come from four rows; a basis segment is given
// its basis directly (a kind whose rows would not fit int16, such as ramp).
enum class SegmentKind { hermite, bezier, basis };

// One row of control values: a point, a gradient or a handle, one per dimension.
using Row = std::array<Value, kMaxDims>;
// Hermite rows: p0, p1, g0, g1. Bezier rows: P0, P1, P2, P3.
using Controls = std::array<Row, 4>;

// The basis matrix [a b c d] (rows) of v(tau) = a tau^3 + b tau^2 + c tau + d.
using Basis = std::array<std::array<Coeff, kMaxDims>, 4>;
struct Segment {
    SegmentKind kind = SegmentKind::hermite;
    int dims = 1;
    Basis basis{};
    // |a| + |b| + |c| < 2^18 in every dimension: evaluation needs no 66-bit step.
    bool small = false;
};

// A segment whose curve leaves int16 somewhere on [0,1]: which dimension,
// the worst value it reaches and by how much it passes the limit.
class SegmentRangeError : public std::runtime_error {
  public:
    SegmentRangeError(int dim, std::int64_t worst, std::int64_t excess);
    int dim;
    std::int64_t worst;
    std::int64_t excess;
};

// Basis only, no range check (the `knot spline` command prints it either way).
// kind is hermite or bezier (std::invalid_argument otherwise).
Segment compute_basis(SegmentKind kind, int dims, const Controls& rows);

// Basis plus the range check: throws SegmentRangeError.
Segment make_segment(SegmentKind kind, int dims, const Controls& rows);

// A SegmentKind::basis segment from its basis, with the range check (throws
// SegmentRangeError). Each |a|, |b|, |c| must be below 2^19 and |d| within
// int16 (std::invalid_argument otherwise): the evaluators rely on it.
Segment make_basis_segment(int dims, const Basis& basis);

// Rocket's ramp p0 + (p1 - p0) tau^2 as a basis segment (a=0, b=p1-p0, c=0,
// d=p0): as Hermite rows its g1 = 2 (p1 - p0) could leave int16.
Segment make_ramp_segment(int dims, const Row& p0, const Row& p1);

// The rounded value of dimension `dim` at t (0..32768), without the int16
// clamp: used by the range check and by callers that offset the result.
std::int64_t eval_precise_wide(const Segment& s, int dim, Param t);

// floor(v + 1/2) of the exact cubic at t in 0..32768, for every dimension.
// Inline, with the dimension count fixed at compile time: this is the hot path
// of every track, and must be as quick as a float evaluation.
inline void eval_precise(const Segment& s, Param t, Value* out);

// The classic shift-truncate Horner (t <= 32767); may be off by a few LSB and
// may step a little outside int16, hence the wider result.
void eval_truncating(const Segment& s, Param t, std::int32_t* out);

// The exact value (as a double, for printing and tests).
double eval_exact(const Segment& s, int dim, Param t);

// The first dimension whose curve leaves [lo, hi] on [0,1]; the worst value
// reached and the excess are filled in. Returns -1 when all stay inside.
struct RangeViolation {
    int dim = -1;
    std::int64_t worst = 0;
    std::int64_t excess = 0;
};
RangeViolation find_range_violation(const Segment& s, std::int64_t lo, std::int64_t hi,
                                    std::int64_t offset = 0);

const char* kind_name(SegmentKind kind);

namespace detail {

// With tau = t / 2^15 the value is N / 2^45, N = a t^3 + b 2^15 t^2 + c 2^30 t
// + d 2^45, and we want floor(N / 2^45 + 1/2). |a|, |b|, |c| < 2^19.

// t's powers, shared by every dimension of an evaluation.
struct Powers {
    std::int64_t t3, t2s, ts; // t^3, 2^15 t^2, 2^30 t (t <= 2^15: each <= 2^45)
};
inline Powers powers(std::int64_t t) {
    return {t * t * t, (t * t) << 15, t << 30};
}

// A small segment (|a| + |b| + |c| < 2^18): |N - d 2^45| <= (2^18 - 1) 2^45, so
// the sum plus 2^44 fits in int64. The three products are independent (no
// Horner chain) and t's powers are shared: on the AMD EPYC where knot bench
// measured the Horner form at 0.88x GLM's float, this form is as quick as it
// (docs/performance.md).
inline std::int64_t precise_small(const Segment& s, int d, const Powers& p) {
    const std::int64_t n = std::int64_t{s.basis[0][d]} * p.t3 +
                           std::int64_t{s.basis[1][d]} * p.t2s + std::int64_t{s.basis[2][d]} * p.ts;
    return ((n + (std::int64_t{1} << 44)) >> 45) + s.basis[3][d];
}

// Any segment, by Horner: acc2 = (a t + b 2^15) t + c 2^30 stays below 2^51;
// only acc2 * t can need more than 64 bits, so it is split.
inline std::int64_t precise_wide(const Segment& s, int d, std::int64_t t) {
    const std::int64_t acc1 = std::int64_t{s.basis[0][d]} * t + std::int64_t{s.basis[1][d]} * 32768;
    const std::int64_t acc2 = acc1 * t + std::int64_t{s.basis[2][d]} * (std::int64_t{1} << 30);
    // Split acc2 = h 2^16 + l (0 <= l < 2^16): acc2 t + 2^44 = 2^16 (h t + 2^28) + l t,
    // and floor of that over 2^45 is floor((h t + 2^28 + floor(l t / 2^16)) / 2^29).
    const std::int64_t h = acc2 >> 16;
    const std::int64_t l = acc2 & 0xffff;
    const std::int64_t x = h * t + ((l * t) >> 16) + (std::int64_t{1} << 28);
    return (x >> 29) + s.basis[3][d];
}

inline std::int64_t precise_one(const Segment& s, int d, std::int64_t t) {
    return s.small ? precise_small(s, d, powers(t)) : precise_wide(s, d, t);
}

// The small/wide choice is made once per evaluation, not per dimension.
template <int D> inline void eval_precise_n(const Segment& s, Param t, Value* out) {
    if (s.small) {
        const Powers p = powers(t);
        for (int d = 0; d < D; ++d)
            out[d] = static_cast<Value>(precise_small(s, d, p));
    } else {
        for (int d = 0; d < D; ++d)
            out[d] = static_cast<Value>(precise_wide(s, d, t));
    }
}

} // namespace detail

inline void eval_precise(const Segment& s, Param t, Value* out) {
    switch (s.dims) {
    case 1:
        return detail::eval_precise_n<1>(s, t, out);
    case 2:
        return detail::eval_precise_n<2>(s, t, out);
    case 3:
        return detail::eval_precise_n<3>(s, t, out);
    case 4:
        return detail::eval_precise_n<4>(s, t, out);
    default:
        for (int d = 0; d < s.dims; ++d)
            out[d] = static_cast<Value>(detail::precise_one(s, d, t));
    }
}

} // namespace knot
