// tcb against 3D Studio: a double-precision model of its Kochanek-Bartels
// keys (the formulas of docs/tracks.md, as lib3ds's float_key_setup and
// lib3ds_float_cubic compute them), written here from the formulas, compared
// with knot's integer tangents and with every sampled frame of random tracks.
#include "splines/tangents.hpp"
#include "splines/track.hpp"

#include "test_track_util.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <vector>

using namespace knot;
using knot::test::Rng;

namespace {

struct RefKey {
    double frame, value, t, c, b;
};

struct RefTangents {
    double in = 0, out = 0; // ds (arriving) and dd (leaving), per segment
};

// 3D Studio's key setup for key c between optional neighbours p and n.
RefTangents ref_tangents(const std::optional<RefKey>& p, const RefKey& c,
                         const std::optional<RefKey>& n) {
    double fp = 1, fn = 1;
    if (p && n) {
        const double dt = 0.5 * (n->frame - p->frame);
        fp = (c.frame - p->frame) / dt;
        fn = (n->frame - c.frame) / dt;
        const double ac = std::fabs(c.c);
        fp = fp + ac - ac * fp;
        fn = fn + ac - ac * fn;
    }
    const double tm = 0.5 * (1 - c.t), cm = 1 - c.c, cp = 1 + c.c, bm = 1 - c.b, bp = 1 + c.b;
    double delm = p ? c.value - p->value : 0, delp = n ? n->value - c.value : 0;
    if (!p) delm = delp;
    if (!n) delp = delm;
    return {tm * cm * bp * fp * delm + tm * cp * bm * fp * delp,
            tm * cp * bp * fn * delm + tm * cm * bm * fn * delp};
}

double hermite(double p0, double p1, double g0, double g1, double u) {
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p0 + (-2 * u3 + 3 * u2) * p1 + (u3 - 2 * u2 + u) * g0 +
           (u3 - u2) * g1;
}

// The model's tangents for every key of a track (closed loops see across
// the seam, as 3D Studio's LIB3DS_SMOOTH flag does).
std::vector<RefTangents> model(const Track& t, bool closed) {
    std::vector<RefKey> k;
    for (const Key& key : t.keys)
        k.push_back({double(key.frame), double(key.value[0]), key.tcb.tension / 4096.0,
                     key.tcb.continuity / 4096.0, key.tcb.bias / 4096.0});
    const std::size_t n = k.size();
    const double period = k[n - 1].frame - k[0].frame;
    std::vector<RefTangents> out;
    for (std::size_t i = 0; i < n; ++i) {
        std::optional<RefKey> p, q;
        if (i > 0)
            p = k[i - 1];
        else if (closed)
            p = RefKey{k[n - 2].frame - period, k[n - 2].value, 0, 0, 0};
        if (i + 1 < n)
            q = k[i + 1];
        else if (closed)
            q = RefKey{k[1].frame + period, k[1].value, 0, 0, 0};
        out.push_back(ref_tangents(p, k[i], q));
    }
    return out;
}

Track random_tcb_track(Rng& rng, int nkeys, bool closed) {
    Track t;
    t.name = "tcb";
    Frame f = rng.range(-50, 50);
    for (int i = 0; i < nkeys; ++i) {
        Key k;
        k.frame = f;
        f += rng.range(1, 90); // uneven spacing
        k.value[0] = rng.range(-6000, 6000);
        k.interp = Interp::tcb;
        k.tcb = Tcb{rng.range(-4096, 4096), rng.range(-4096, 4096), rng.range(-4096, 4096)};
        t.keys.push_back(k);
    }
    if (closed) {
        t.after = Extrapolation::loop;
        t.keys.back().value = t.keys.front().value;
    }
    return t;
}

} // namespace

TEST_CASE("tcb_tangents: each tangent is 3D Studio's, rounded to the nearest integer") {
    Rng rng(14);
    for (int n = 0; n < 20000; ++n) {
        TangentInput in;
        in.has_prev = n % 7 != 0;
        in.has_next = n % 11 != 0 || !in.has_prev;
        in.prev_delta = rng.range(-65535, 65535);
        in.next_delta = rng.range(-65535, 65535);
        in.prev_length = rng.range(1, n % 3 == 0 ? 100000 : 100);
        in.next_length = rng.range(1, n % 5 == 0 ? 100000 : 100);
        const Tcb tcb{rng.range(-4096, 4096), rng.range(-4096, 4096), rng.range(-4096, 4096)};
        const RefKey c{0, 0, tcb.tension / 4096.0, tcb.continuity / 4096.0, tcb.bias / 4096.0};
        std::optional<RefKey> p, q;
        if (in.has_prev) p = RefKey{-double(in.prev_length), -double(in.prev_delta), 0, 0, 0};
        if (in.has_next) q = RefKey{double(in.next_length), double(in.next_delta), 0, 0, 0};
        const RefTangents ref = ref_tangents(p, c, q);
        const KeyTangents got = tcb_tangents(in, tcb);
        CAPTURE(n);
        if (in.has_prev) CHECK(std::fabs(double(got.in) - ref.in) <= 0.5 + 1e-6);
        if (in.has_next) CHECK(std::fabs(double(got.out) - ref.out) <= 0.5 + 1e-6);
    }
}

TEST_CASE("tcb_tangents: hand-computed 3D Studio cases") {
    // Uneven spacing 10 | 30, C = 0.5: fn = 2*30/40 = 1.5, fn' = 1.5 + 0.5 - 0.75 = 1.25;
    // fp = 0.5, fp' = 0.75. out = 1/2 [1.5 * 1000 + 0.5 * 2000] * 1.25 = 1562.5 -> 1563;
    // in = 1/2 [0.5 * 1000 + 1.5 * 2000] * 0.75 = 1312.5 -> 1313.
    TangentInput in{true, true, 1000, 2000, 10, 30};
    KeyTangents t = tcb_tangents(in, Tcb{0, 2048, 0});
    CHECK(t.out == 1563);
    CHECK(t.in == 1313);
    // End keys: out = (1-T)(1+CB) d, in = (1-T)(1-CB) d. T=0.5, C=0.5, B=0.5: 0.625 and 0.375.
    TangentInput first{false, true, 0, 800, 0, 10};
    CHECK(tcb_tangents(first, Tcb{2048, 2048, 2048}).out == 500);
    TangentInput last{true, false, 800, 0, 10, 0};
    CHECK(tcb_tangents(last, Tcb{2048, 2048, 2048}).in == 300);
    CHECK_THROWS_AS(tcb_tangents(in, Tcb{4097, 0, 0}), std::invalid_argument);
}

TEST_CASE("tcb tracks are 3D Studio's curves at every frame, within 1 LSB") {
    Rng rng(3);
    int built = 0, compared = 0;
    double worst = 0;
    for (int n = 0; n < 300; ++n) {
        const bool closed = n % 4 == 0;
        Track t = random_tcb_track(rng, (closed ? 3 : 2) + n % 7, closed);
        if (!try_build_track(t).empty()) continue;
        ++built;
        const std::vector<RefTangents> ref = model(t, closed);
        for (std::size_t i = 0; i + 1 < t.keys.size(); ++i) {
            const Key &a = t.keys[i], &b = t.keys[i + 1];
            const std::int64_t len = b.frame - a.frame;
            for (Frame f = a.frame; f <= b.frame; ++f) {
                // The sampler's t (Q1.15, the contract of docs/tracks.md) as the model's u.
                const double u =
                    std::floor(double(f - a.frame) * 32768.0 / double(len) + 0.5) / 32768.0;
                const double v = hermite(a.value[0], b.value[0], ref[i].out, ref[i + 1].in, u);
                const double err = std::fabs(double(knot::test::at(t, f)) - v);
                worst = std::max(worst, err);
                CHECK(err <= 1.0);
                ++compared;
            }
        }
    }
    CHECK(built >= 200);
    CHECK(compared > 20000);
    MESSAGE("worst tcb difference from the 3D Studio model: " << worst << " LSB");
}
