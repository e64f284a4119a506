// sample_derivative: the exact slope the plot draws, per frame, in both modes.
#include "tests/splines/test_track_util.hpp"

#include <doctest/doctest.h>

using knot::EvalMode;
using knot::Interp;
using knot::test::track1;

TEST_CASE("derivative of linear and smooth segments, and zero while holding") {
    auto t = track1({{10, 0, Interp::smooth}, {60, 100, Interp::linear}, {110, 0}});
    knot::build_track(t);
    double d[knot::kMaxDims];
    knot::sample_derivative(t, 60, EvalMode::spline, d);
    CHECK(d[0] == -2.0); // linear segment: -100 over 50 frames
    knot::sample_derivative(t, 10, EvalMode::spline, d);
    CHECK(d[0] == 0.0); // smoothstep leaves flat
    knot::sample_derivative(t, 35, EvalMode::spline, d);
    CHECK(d[0] == 3.0); // smoothstep's slope at its middle: 1.5 x 100 / 50
    knot::sample_derivative(t, 35, EvalMode::linear, d);
    CHECK(d[0] == 2.0);
    knot::sample_derivative(t, 5, EvalMode::spline, d);
    CHECK(d[0] == 0.0); // before the first key: hold
    knot::sample_derivative(t, 500, EvalMode::spline, d);
    CHECK(d[0] == 0.0); // after the last key: hold
}

TEST_CASE("derivative of a step key is zero, of a hermite key its tangent over the length") {
    auto t = track1({{0, 5, Interp::step}, {10, 50, Interp::hermite}, {30, 70}});
    t.keys[1].tangent_out[0] = 40; // g0, per whole segment
    t.keys[1].tangent_in[0] = 0;
    knot::build_track(t);
    double d[knot::kMaxDims];
    knot::sample_derivative(t, 3, EvalMode::spline, d);
    CHECK(d[0] == 0.0);
    knot::sample_derivative(t, 3, EvalMode::linear, d);
    CHECK(d[0] == 0.0); // step stays step in linear mode
    knot::sample_derivative(t, 10, EvalMode::spline, d);
    CHECK(d[0] == 2.0); // g0 / 20 frames
    knot::sample_derivative(t, 10, EvalMode::linear, d);
    CHECK(d[0] == 1.0); // 20 over 20 frames
}
