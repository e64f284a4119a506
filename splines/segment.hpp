// Cubic Hermite and Bezier segments in int16 fixed point: the article's
// spl_init_matrix_* (basis computed once) and spl_calc_spline_value, done right.
#pragma once

#include "splines/fixed.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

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
    // The quick form (detail::precise_small) is exact: |a| + |b| + |c| < 2^18 in
    // every dimension, or the segment is range-checked (its curve stays in
    // int16, so |v - d| < 2^16 bounds the sums). Every segment of a built track.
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
// Inline, for one evaluation at a time (a scene sampling its tracks at one
// frame); it switches on the dimension count each call, so many evaluations
// of one track go through eval_precise_batch instead.
inline void eval_precise(const Segment& s, Param t, Value* out);

// One evaluation of a batch: which segment, at which t (0..32768).
struct SegmentAt {
    const Segment* segment = nullptr;
    Param t = 0;
};

// eval_precise of *at[k].segment at at[k].t for k in 0..n-1, into
// out[k * dims + d]. Every segment has `dims` dimensions (the segments of one
// track) and is small (range-checked, as make_segment's and every built
// track's are). The dimension count is dispatched on once for the whole
// batch, not once per evaluation as eval_precise must, and there is no
// small/wide test: the track sampler (sample_frames) and `knot bench` both
// evaluate through this.
void eval_precise_batch(const SegmentAt* at, std::size_t n, int dims, Value* out);

// How eval_precise_batch computes: one evaluation's dimensions one after
// another (scalar), or, on x86-64 CPUs with AVX2 and for 1 to 4 dimensions,
// as the four 64-bit lanes of one register (avx2). Both give the same values:
// integer arithmetic, exact either way.
enum class BatchPath : std::uint8_t { scalar, avx2 };
BatchPath batch_path(int dims); // the path this CPU takes for `dims` dimensions
const char* batch_path_name(BatchPath path);
// With the path chosen by the caller (tests and the bench compare the two);
// avx2 where batch_path(dims) is scalar computes the scalar way.
void eval_precise_batch(const SegmentAt* at, std::size_t n, int dims, Value* out, BatchPath path);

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
    std::int64_t t, t2, ts; // t, t^2 and 2^15 t (t <= 2^15)
};
inline Powers powers(std::int64_t t) {
    return {t, t * t, t << 15};
}

// A small segment: N - d 2^45 = m t with m = a t^2 + b 2^15 t + c 2^30, where
// |m| < 3 2^49. N - d 2^45 is (v - d) 2^45 for the exact value v, so it is
// below 2^61 when the curve stays in int16 (a range-checked segment), and at
// most (2^18 - 1) 2^45 when |a| + |b| + |c| < 2^18: plus 2^44 it fits int64
// either way. Three multiplies per dimension and one for t's powers: on the
// AMD EPYC, where knot bench measured the Horner form at 0.88x GLM's float,
// multiplies are what the evaluation waits on (docs/performance.md).
inline std::int64_t precise_small(const Segment& s, int d, const Powers& p) {
    const std::int64_t m = std::int64_t{s.basis[0][d]} * p.t2 + std::int64_t{s.basis[1][d]} * p.ts +
                           std::int64_t{s.basis[2][d]} * (std::int64_t{1} << 30);
    return ((m * p.t + (std::int64_t{1} << 44)) >> 45) + s.basis[3][d];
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

// Every dimension of a small segment.
template <int D> inline void eval_small_n(const Segment& s, Param t, Value* out) {
    const Powers p = powers(t);
    for (int d = 0; d < D; ++d)
        out[d] = static_cast<Value>(precise_small(s, d, p));
}

// Every dimension of a segment that is not small. Out of line: inlined, its
// operands are loaded (and spilled) ahead of the small/wide test, which cost
// the small form about 6% on the AMD EPYC.
template <int D> [[gnu::noinline]] void eval_wide_n(const Segment& s, Param t, Value* out) {
    for (int d = 0; d < D; ++d)
        out[d] = static_cast<Value>(precise_wide(s, d, t));
}

// The small/wide choice is made once per evaluation, not per dimension.
template <int D> inline void eval_precise_n(const Segment& s, Param t, Value* out) {
    if (s.small)
        eval_small_n<D>(s, t, out);
    else
        eval_wide_n<D>(s, t, out);
}

// Calls f(std::integral_constant<int, D>) for dims = D in 1..4, so the
// dimension loop is unrolled; false for other counts (the caller's loop).
template <class F> inline bool with_dims(int dims, F&& f) {
    switch (dims) {
    case 1:
        return f(std::integral_constant<int, 1>{}), true;
    case 2:
        return f(std::integral_constant<int, 2>{}), true;
    case 3:
        return f(std::integral_constant<int, 3>{}), true;
    case 4:
        return f(std::integral_constant<int, 4>{}), true;
    default:
        return false;
    }
}

} // namespace detail

inline void eval_precise(const Segment& s, Param t, Value* out) {
    if (!detail::with_dims(s.dims, [&](auto d) { detail::eval_precise_n<d>(s, t, out); }))
        for (int d = 0; d < s.dims; ++d)
            out[d] = static_cast<Value>(detail::precise_one(s, d, t));
}

} // namespace knot
