// Helpers shared by the track tests: building tracks from short key lists and
// a deterministic pseudo-random generator (same sequence on every machine).
#pragma once

#include "splines/track.hpp"

#include <cstdint>
#include <initializer_list>
#include <string>

namespace knot::test {

struct Rng {
    std::uint64_t state;
    explicit Rng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    std::uint32_t next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::uint32_t>(state >> 33);
    }
    // Uniform-ish in [lo, hi].
    std::int32_t range(std::int32_t lo, std::int32_t hi) {
        return lo + static_cast<std::int32_t>(next() % static_cast<std::uint32_t>(hi - lo + 1));
    }
};

struct K {
    Frame frame;
    std::int32_t value;
    Interp interp = Interp::linear;
};

// A 1-D plain track (q=0) from (frame, value, interp) keys, not yet built:
// call build_track (or try_build_track) before sampling it.
inline Track track1(std::initializer_list<K> keys, Interp all = Interp::linear,
                    bool use_all = false) {
    Track t;
    t.name = std::string("t");
    for (const K& k : keys) {
        Key key;
        key.frame = k.frame;
        key.value[0] = k.value;
        key.interp = use_all ? all : k.interp;
        t.keys.push_back(key);
    }
    return t;
}

inline std::int32_t at(const Track& t, Frame f, EvalMode mode = EvalMode::spline) {
    return sample(t, f, mode)[0];
}

} // namespace knot::test
