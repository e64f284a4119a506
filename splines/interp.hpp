// The interpolation kinds of keys, as one table: each kind's name, what it
// does, how its segment is made and which numbers a key of it may carry. The
// track builder, sampler, file parser and writer, the tools and the tests all
// read this table, so a new kind is one enum value plus one row here.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace knot {

// How a key moves towards the next key (rocket's enum, ending in its count).
enum class Interp : std::uint8_t {
    step,
    linear,
    smooth,
    hermite,
    bezier,
    catmull_rom,
    tcb,
    auto_clamped,
    ramp,
    count
};
inline constexpr int kInterpCount = static_cast<int>(Interp::count);

// How the segment from key i (p0) to key i+1 (p1) is made.
enum class SegmentShape : std::uint8_t {
    hold,    // no curve: p0 until the next key
    line,    // no curve: p0 + (p1 - p0) tau, evaluated directly
    hermite, // Hermite rows p0, p1, g0, g1, with g0/g1 from the kind's TangentRule
    bezier,  // Bezier rows p0, p0 + h0, p1 + h1, p1 (h0/h1: the key's handle offsets)
    ramp,    // basis a=0, b=p1-p0, c=0, d=p0 directly: its Hermite g1 = 2(p1-p0)
             // can leave int16 when its values never do
};

// Where the tangents (or handles) of a hermite/bezier shape come from.
enum class TangentRule : std::uint8_t {
    none,        // the shape has no tangents
    zero,        // both tangents 0
    given,       // the numbers written on the key (Key::tangent_out / tangent_in)
    catmull_rom, // tangents.hpp, from the neighbouring keys
    tcb,         // tangents.hpp, shaped by the keys' tension/continuity/bias
    auto_clamped // tangents.hpp, never overshooting
};

// Which numbers may follow the kind's name on a key line: none, or 2 x dims.
enum class KeyNumbers : std::uint8_t { none, tangents, handles };

struct InterpInfo {
    Interp kind;
    const char* name; // as written in track files
    const char* rule; // what the segment does, one line (docs/tracks.md says more)
    SegmentShape shape;
    TangentRule tangents;
    KeyNumbers numbers;
    bool tcb; // the keys' tension=/continuity=/bias= shape it
};

inline constexpr InterpInfo kInterps[kInterpCount] = {
    {Interp::step, "step", "holds this key's value until the next key", SegmentShape::hold,
     TangentRule::none, KeyNumbers::none, false},
    {Interp::linear, "linear", "a straight line", SegmentShape::line, TangentRule::none,
     KeyNumbers::none, false},
    {Interp::smooth, "smooth", "smoothstep: flat at both keys", SegmentShape::hermite,
     TangentRule::zero, KeyNumbers::none, false},
    {Interp::hermite, "hermite", "cubic with the given tangents (none: all zero)",
     SegmentShape::hermite, TangentRule::given, KeyNumbers::tangents, false},
    {Interp::bezier, "bezier", "cubic Bezier with the given handle offsets", SegmentShape::bezier,
     TangentRule::given, KeyNumbers::handles, false},
    {Interp::catmull_rom, "catmull-rom", "automatic tangents from the neighbouring keys",
     SegmentShape::hermite, TangentRule::catmull_rom, KeyNumbers::none, false},
    {Interp::tcb, "tcb", "Kochanek-Bartels (3D Studio) tangents, shaped by tension/continuity/bias",
     SegmentShape::hermite, TangentRule::tcb, KeyNumbers::none, true},
    {Interp::auto_clamped, "auto-clamped", "automatic tangents that never overshoot",
     SegmentShape::hermite, TangentRule::auto_clamped, KeyNumbers::none, false},
    {Interp::ramp, "ramp", "p0 + (p1 - p0) tau^2: flat at this key, fastest at the next (Rocket)",
     SegmentShape::ramp, TangentRule::none, KeyNumbers::none, false},
};

namespace detail {
constexpr bool interp_table_ok() {
    for (int i = 0; i < kInterpCount; ++i) {
        const InterpInfo& k = kInterps[i];
        if (static_cast<int>(k.kind) != i) return false; // rows in enum order
        if (k.tcb != (k.tangents == TangentRule::tcb)) return false;
        const bool curve = k.shape == SegmentShape::hermite || k.shape == SegmentShape::bezier;
        if (curve == (k.tangents == TangentRule::none)) return false;
        if ((k.numbers != KeyNumbers::none) != (k.tangents == TangentRule::given)) return false;
    }
    return true;
}
} // namespace detail
static_assert(detail::interp_table_ok(), "kInterps: one consistent row per Interp, in order");

// The row of a kind; an out-of-range value gets the step row's behaviour
// with the name "unknown".
const InterpInfo& interp_info(Interp interp);
const char* interp_name(Interp interp); // "catmull-rom", "auto-clamped", ...
// Returns false for an unknown name.
bool interp_from_name(std::string_view name, Interp& out);
// Every name, for messages: "step, linear, ... or ramp".
std::string interp_name_list();
// The kinds that take numbers after their name: "hermite or bezier".
std::string interp_numbers_list();

// The automatic tangent rules: computed from the neighbouring keys.
constexpr bool automatic(TangentRule r) {
    return r == TangentRule::catmull_rom || r == TangentRule::tcb || r == TangentRule::auto_clamped;
}

} // namespace knot
