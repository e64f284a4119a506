// Orientation tracks against the double reference (tests/support/
// quat_reference.hpp): slerp within 0.05 degrees and squad within 0.1 degrees
// at every frame, norms within 1 +- 2^-12, a constant step within a slerp
// segment, the short way after building, and squad's smoothness at keys.
#include "splines/orientation.hpp"

#include "test_track_util.hpp"
#include "tests/support/quat_reference.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace knot;

namespace {

Key euler_key(Frame f, std::int32_t yaw, std::int32_t pitch, std::int32_t roll, Interp interp) {
    return make_euler_key(f, yaw, pitch, roll, interp);
}

Track orientation_track() {
    return make_orientation_track("o");
}

// Random keys: orientations anywhere, segments of min_length..150 frames.
Track random_track(test::Rng& rng, int keys, Interp interp, bool tcb = false, int min_length = 2) {
    Track t = orientation_track();
    Frame f = rng.range(-50, 50);
    for (int i = 0; i < keys; ++i) {
        Key k = euler_key(f, rng.range(-32768, 32768), rng.range(-16384, 16384),
                          rng.range(-32768, 32768), interp);
        if (tcb) k.tcb = {rng.range(-2048, 2048), rng.range(-2048, 2048), rng.range(-2048, 2048)};
        t.keys.push_back(k);
        f += rng.range(min_length, 150);
    }
    build_track(t);
    return t;
}

ref::Q real(const TrackValue& v) {
    return {v[0] / 16384.0, v[1] / 16384.0, v[2] / 16384.0, v[3] / 16384.0};
}

ref::Keys reference_keys(const Track& t) {
    ref::Keys k;
    for (std::size_t i = 0; i < t.keys.size(); ++i) {
        k.frames.push_back(t.keys[i].frame);
        k.q.push_back(ref::unit(real(t.resolved[i])));
        const Tcb& p = t.keys[i].tcb;
        k.tcb.push_back({p.tension / 4096.0, p.continuity / 4096.0, p.bias / 4096.0});
        k.use_tcb = k.use_tcb || t.keys[i].interp == Interp::tcb;
    }
    return k;
}

double norm_error(const TrackValue& v) {
    return std::fabs(ref::norm(real(v)) - 1);
}

// The body-frame angular velocity from frame f to f + 1, degrees per frame.
ref::V omega(const Track& t, Frame f, EvalMode mode) {
    const ref::Q a = ref::unit(real(sample(t, f, mode))),
                 b = ref::unit(real(sample(t, f + 1, mode)));
    ref::Q r = ref::mul(ref::conj(a), b);
    if (r.w < 0) r = {-r.w, -r.x, -r.y, -r.z};
    return ref::scale(ref::log(r), 2 * 180 / ref::kPi);
}

double velocity_jump(const Track& t, Frame key, EvalMode mode) {
    return ref::length(ref::sub(omega(t, key, mode), omega(t, key - 1, mode)));
}

} // namespace

TEST_CASE(
    "slerp is within 0.05 degrees of the double reference at every frame, norms within 2^-12") {
    test::Rng rng(21);
    double worst_angle = 0, worst_norm = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const Track t = random_track(rng, 2, Interp::linear);
        const ref::Keys k = reference_keys(t);
        for (Frame f = t.keys[0].frame; f <= t.keys[1].frame; ++f) {
            const TrackValue v = sample(t, f, EvalMode::spline);
            const double u = (f - k.frames[0]) / (k.frames[1] - k.frames[0]);
            worst_angle =
                std::fmax(worst_angle, ref::angle_deg(real(v), ref::slerp(k.q[0], k.q[1], u)));
            worst_norm = std::fmax(worst_norm, norm_error(v));
        }
    }
    CHECK(worst_angle <= 0.05);
    CHECK(worst_norm <= 1.0 / 4096);
    MESSAGE("slerp: worst " << worst_angle << " degrees, worst |q| - 1 " << worst_norm);
}

TEST_CASE("slerp turns by the same angle every frame of a segment") {
    test::Rng rng(22);
    double worst = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Track t = random_track(rng, 2, Interp::linear);
        const Frame f0 = t.keys[0].frame, f1 = t.keys[1].frame;
        const double step = ref::angle_deg(real(t.resolved[0]), real(t.resolved[1])) / (f1 - f0);
        for (Frame f = f0; f < f1; ++f) {
            const double a = ref::angle_deg(real(sample(t, f, EvalMode::linear)),
                                            real(sample(t, f + 1, EvalMode::linear)));
            worst = std::fmax(worst, std::fabs(a - step));
        }
    }
    // Two Q14 roundings, each within 0.0071 degrees of the exact rotation.
    CHECK(worst <= 0.015);
    MESSAGE("slerp step: worst deviation " << worst << " degrees per frame");
}

TEST_CASE("building turns every key to the previous key's hemisphere, unless the segment is long") {
    test::Rng rng(23);
    for (int trial = 0; trial < 100; ++trial) {
        const Track t = random_track(rng, 8, Interp::catmull_rom);
        for (std::size_t i = 1; i < t.keys.size(); ++i) {
            std::int64_t d = 0;
            for (std::size_t c = 0; c < 4; ++c)
                d += std::int64_t{t.resolved[i][c]} * t.resolved[i - 1][c];
            CHECK(d >= 0);
        }
    }
    // A quarter turn about y the long way: 270 degrees, in equal steps.
    Track t = orientation_track();
    t.keys.push_back(euler_key(0, 0, 0, 0, Interp::linear));
    t.keys.push_back(euler_key(90, 16384, 0, 0, Interp::linear));
    t.keys[0].long_way = true;
    build_track(t);
    CHECK(t.resolved[1][0] == -11585); // cos 45 degrees, negated
    CHECK(t.resolved[1][2] == -11585);
    const double step =
        ref::angle_deg(real(sample(t, 0, EvalMode::linear)), real(sample(t, 1, EvalMode::linear)));
    CHECK(step == doctest::Approx(3.0).epsilon(0.002)); // 270 degrees over 90 frames
    // Halfway: y rotated by 135 degrees, i.e. (cos 67.5, 0, sin 67.5, 0) up to sign.
    const TrackValue mid = sample(t, 45, EvalMode::linear);
    CHECK(std::abs(std::abs(mid[0]) - 6270) <= 1);  // 16384 cos 67.5 = 6269.95
    CHECK(std::abs(std::abs(mid[2]) - 15137) <= 1); // 16384 sin 67.5 = 15136.9
}

TEST_CASE("squad is within 0.1 degrees of the double reference at every frame") {
    test::Rng rng(24);
    double worst = 0, worst_norm = 0;
    for (int trial = 0; trial < 120; ++trial) {
        const bool tcb = trial % 2 == 1;
        const Track t = random_track(rng, 5, tcb ? Interp::tcb : Interp::catmull_rom, tcb);
        const ref::Keys k = reference_keys(t);
        for (std::size_t i = 0; i + 1 < t.keys.size(); ++i) {
            const auto c = ref::controls(k, static_cast<int>(i));
            for (Frame f = t.keys[i].frame; f <= t.keys[i + 1].frame; ++f) {
                const double u = (f - k.frames[i]) / (k.frames[i + 1] - k.frames[i]);
                const TrackValue v = sample(t, f, EvalMode::spline);
                worst = std::fmax(
                    worst, ref::angle_deg(real(v), ref::squad(k.q[i], k.q[i + 1], c[0], c[1], u)));
                worst_norm = std::fmax(worst_norm, norm_error(v));
            }
        }
    }
    CHECK(worst <= 0.1);
    CHECK(worst_norm <= 1.0 / 4096);
    MESSAGE("squad: worst " << worst << " degrees, worst |q| - 1 " << worst_norm);
}

TEST_CASE("squad's angular velocity jumps at interior keys by at most a quarter of slerp's") {
    test::Rng rng(25);
    double worst_ratio = 0;
    for (int trial = 0; trial < 100; ++trial) {
        // Segments of 20 frames or more: a jump is measured over one frame on
        // each side, which sees squad's acceleration too.
        const Track t = random_track(rng, 6, Interp::catmull_rom, false, 20);
        for (std::size_t i = 1; i + 1 < t.keys.size(); ++i) {
            const Frame f = t.keys[i].frame;
            const double lin = velocity_jump(t, f, EvalMode::linear);
            const double spl = velocity_jump(t, f, EvalMode::spline);
            CHECK(spl <= lin / 4);
            worst_ratio = std::fmax(worst_ratio, spl / lin);
        }
    }
    MESSAGE("squad / slerp velocity jump: worst ratio " << worst_ratio);
}

TEST_CASE("a closed loop is smooth across the seam") {
    Track t = orientation_track();
    t.after = Extrapolation::loop;
    const std::int32_t keys[][3] = {
        {0, 0, 0}, {12000, 5000, -3000}, {30000, -8000, 9000}, {50000, 2000, 20000}, {65536, 0, 0}};
    for (int i = 0; i < 5; ++i)
        t.keys.push_back(
            euler_key(i * 60, keys[i][0], keys[i][1], keys[i][2], Interp::catmull_rom));
    build_track(t);
    const Frame seam = 240;
    // The last key is the first orientation (its quaternion negated).
    CHECK(std::abs(t.resolved[4][0]) == 16384);
    const double jump = velocity_jump(t, seam, EvalMode::spline);
    CHECK(ref::length(omega(t, seam, EvalMode::spline)) > 1.0);
    CHECK(jump <= velocity_jump(t, seam, EvalMode::linear) / 4);
    // Not closed (the last key a hair off the first orientation): the end
    // tangents are the chords, so the seam has a kink.
    Track looped_open = t;
    looped_open.keys[4].value[0] = 65535; // not the same orientation: not closed
    build_track(looped_open);
    CHECK(velocity_jump(looped_open, seam, EvalMode::spline) > 4 * jump);
}

TEST_CASE("hold before and after the keys; step holds a key; bad keys are reported") {
    Track t = orientation_track();
    t.keys.push_back(euler_key(10, 0, 0, 0, Interp::step));
    t.keys.push_back(euler_key(20, 16384, 0, 0, Interp::linear));
    build_track(t);
    CHECK(sample(t, 0, EvalMode::spline) == sample(t, 10, EvalMode::spline));
    CHECK(sample(t, 19, EvalMode::spline) == sample(t, 10, EvalMode::spline));
    CHECK(sample(t, 99, EvalMode::spline)[2] == 11585);
    CHECK(sample(t, 99, EvalMode::spline)[0] == 11585);

    Track bad = orientation_track();
    Key k;
    k.form = KeyForm::axis_angle;
    k.line = 7, k.column = 3;
    bad.keys.push_back(k); // zero axis
    Key smooth = euler_key(5, 0, 0, 0, Interp::smooth);
    bad.keys.push_back(smooth);
    const std::vector<TrackIssue> issues = try_build_track(bad);
    REQUIRE(issues.size() == 2);
    CHECK(issues[0].message == "zero axis");
    CHECK(issues[0].line == 7);
    CHECK(issues[1].message == "interpolation 'smooth' on an orientation track");
    CHECK_FALSE(bad.built);
}
