// Many evaluations at once (eval_precise_batch), for the track sampler and
// the bench: the dimension count is dispatched on once per batch, and where
// the CPU has AVX2 one evaluation's dimensions are the four lanes of one
// register, which on the AMD EPYC is what makes fixed point beat GLM's float
// (docs/performance.md).
#include "splines/segment.hpp"

#include <cassert>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define KNOT_BATCH_AVX2 1
#include <immintrin.h>
#endif

namespace knot {

namespace {

// One track's evaluations with the dimension count fixed at compile time.
template <int D> void eval_batch_n(const SegmentAt* at, std::size_t n, Value* out) {
    for (std::size_t k = 0; k < n; ++k, out += D) {
        assert(at[k].segment->small && at[k].segment->dims == D);
        detail::eval_small_n<D>(*at[k].segment, at[k].t, out);
    }
}

void eval_batch_scalar(const SegmentAt* at, std::size_t n, int dims, Value* out) {
    if (!detail::with_dims(dims, [&](auto d) { eval_batch_n<d>(at, n, out); }))
        for (std::size_t k = 0; k < n; ++k, out += dims)
            eval_precise(*at[k].segment, at[k].t, out);
}

#ifdef KNOT_BATCH_AVX2

bool cpu_has_avx2() {
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return has;
}

// Basis row r's first four values, as 64-bit lanes.
__attribute__((target("avx2"))) inline __m256i row(const Segment& s, int r) {
    return _mm256_cvtepi32_epi64(_mm_loadu_si128(
        reinterpret_cast<const __m128i*>(s.basis[static_cast<std::size_t>(r)].data())));
}

// detail::precise_small in four 64-bit lanes, dimensions 0..3 of one
// evaluation (a basis row holds kMaxDims values, so four can always be
// read; lanes past `dims` are computed and not kept). The products are the
// scalar ones: a t^2 and b 2^15 t are 32 x 32 -> 64-bit signed multiplies
// (t^2 and 2^15 t are at most 2^30), and m t is taken modulo 2^64 from m's
// two 32-bit halves, which is exact because m t + 2^44 fits int64. AVX2 has
// no 64-bit arithmetic shift, but a logical one differs from it by 2^19 at
// most, a multiple of 2^16: the int16 result is the same.
__attribute__((target("avx2"))) void eval_batch_avx2(const SegmentAt* at, std::size_t n, int dims,
                                                     Value* out) {
    static_assert(kMaxDims >= 4);
    const __m256i half = _mm256_set1_epi64x(std::int64_t{1} << 44);
    // Bytes 0-1 and 8-9 of each 128-bit half: the low 16 bits of each lane.
    const __m256i low16 =
        _mm256_setr_epi8(0, 1, 8, 9, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 1, 8, 9, -1,
                         -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    for (std::size_t k = 0; k < n; ++k) {
        const Segment& s = *at[k].segment;
        assert(s.small && s.dims == dims);
        const std::int64_t t = at[k].t;
        const __m256i vt = _mm256_set1_epi64x(t);
        const __m256i m = _mm256_add_epi64(
            _mm256_add_epi64(_mm256_mul_epi32(row(s, 0), _mm256_set1_epi64x(t * t)),
                             _mm256_mul_epi32(row(s, 1), _mm256_set1_epi64x(t << 15))),
            _mm256_slli_epi64(row(s, 2), 30));
        const __m256i mt =
            _mm256_add_epi64(_mm256_mul_epu32(m, vt),
                             _mm256_slli_epi64(_mm256_mul_epi32(_mm256_srli_epi64(m, 32), vt), 32));
        const __m256i v = _mm256_shuffle_epi8(
            _mm256_add_epi64(_mm256_srli_epi64(_mm256_add_epi64(mt, half), 45), row(s, 3)), low16);
        const __m128i four =
            _mm_unpacklo_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
        // Four values go out where the batch has room for them (values past
        // this evaluation's are overwritten by the next ones); near the end,
        // through a copy.
        const std::size_t first = k * static_cast<std::size_t>(dims);
        Value* dst = out + first;
        if (first + 4 <= n * static_cast<std::size_t>(dims)) {
            _mm_storel_epi64(reinterpret_cast<__m128i*>(dst), four);
        } else {
            Value tail[4];
            _mm_storel_epi64(reinterpret_cast<__m128i*>(tail), four);
            std::memcpy(dst, tail, sizeof(Value) * static_cast<std::size_t>(dims));
        }
    }
}

#endif

} // namespace

BatchPath batch_path(int dims) {
#ifdef KNOT_BATCH_AVX2
    if (dims >= 1 && dims <= 4 && cpu_has_avx2()) return BatchPath::avx2;
#endif
    (void)dims;
    return BatchPath::scalar;
}

const char* batch_path_name(BatchPath path) {
    return path == BatchPath::avx2 ? "avx2" : "scalar";
}

void eval_precise_batch(const SegmentAt* at, std::size_t n, int dims, Value* out, BatchPath path) {
#ifdef KNOT_BATCH_AVX2
    if (path == BatchPath::avx2 && batch_path(dims) == BatchPath::avx2)
        return eval_batch_avx2(at, n, dims, out);
#endif
    (void)path;
    eval_batch_scalar(at, n, dims, out);
}

void eval_precise_batch(const SegmentAt* at, std::size_t n, int dims, Value* out) {
    eval_precise_batch(at, n, dims, out, batch_path(dims));
}

} // namespace knot
