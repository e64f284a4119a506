// Automatic key tangents (catmull-rom, Kochanek-Bartels, auto-clamped) in
// integer arithmetic, scaled for uneven key spacing so that the velocity in
// value per frame is the same on both sides of a key (C1 in frame time).
#pragma once

#include "splines/rounding.hpp"
#include "splines/track.hpp"

#include <cstdint>

namespace knot {

// One dimension around key i. Deltas are p[i]-p[i-1] and p[i+1]-p[i], lengths
// the neighbouring segments in frames. Preconditions (checked, std::invalid_argument):
// |delta| <= 65535 and 1 <= length <= 2^26 for every neighbour present.
struct TangentInput {
    bool has_prev = false;
    bool has_next = false;
    std::int64_t prev_delta = 0;
    std::int64_t next_delta = 0;
    std::int64_t prev_length = 0;
    std::int64_t next_length = 0;
};

// in: the tangent arriving at the key, in units of the previous segment (its
// g1). out: the tangent leaving the key, in units of the next segment (its g0).
// Velocity per frame is in/prev_length and out/next_length.
struct KeyTangents {
    std::int64_t in = 0;
    std::int64_t out = 0;
};

// Interior key: velocity (p[i+1]-p[i-1]) / (prev_length+next_length), so
// out = (p[i+1]-p[i-1]) * next_length / (sum), in = same * prev_length / (sum).
// End key (one neighbour): the chord to that neighbour.
KeyTangents catmull_rom_tangents(const TangentInput& in);

// Kochanek-Bartels exactly as 3D Studio computes it (lib3ds's
// float_key_setup), with T, C, B the key's parameters, dprev/dnext the
// neighbour deltas and sum = prev_length + next_length:
//   fn = 2 next_length / sum,  fp = 2 prev_length / sum,
//   fn' = fn + |C| - |C| fn,    fp' = fp + |C| - |C| fp   (the continuity blend)
//   out = (1-T)/2 [(1+C)(1+B) dprev + (1-C)(1-B) dnext] fn'
//   in  = (1-T)/2 [(1-C)(1+B) dprev + (1+C)(1-B) dnext] fp'
// End key (one neighbour, chord d used for both sides, fp = fn = 1):
//   out = (1-T)(1+CB) d (first key),  in = (1-T)(1-CB) d (last key).
// Each tangent is the exact value for the Q12 parameters, rounded once to the
// nearest integer (halves away from zero). With C=0 the blend vanishes and
// T=C=B=0 is catmull-rom exactly.
KeyTangents tcb_tangents(const TangentInput& in, const Tcb& tcb);

// A key at a local extremum or plateau (neighbour deltas of opposite sign or
// zero) is flat. Otherwise the catmull-rom velocity, clamped so that no
// tangent exceeds 3x the chord of its segment: with both tangents of a segment
// within [0, 3 * chord] the cubic is monotone (the de Boor-Swartz box of the
// Fritsch-Carlson conditions), so it never leaves the range of its two keys.
// The velocity is clamped, not each tangent, so C1 survives the clamp.
// End key: the chord.
KeyTangents auto_clamped_tangents(const TangentInput& in);

} // namespace knot
