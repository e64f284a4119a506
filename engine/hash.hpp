// The one integer hash for deterministic "noise": the starfield's stars and
// the synth's per-note noise seeds come from it, never from a random device.
#pragma once

#include <cstdint>

namespace knot {

// lowbias32: a well-mixed 32-bit integer hash, fixed forever (goldens and the
// soundtrack's hashes depend on it).
constexpr std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

} // namespace knot
