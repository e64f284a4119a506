// Segments: the article's worked example, the basis matrices, the precise
// and truncating evaluators and the range check.
#include "splines/segment.hpp"

#include <doctest/doctest.h>

namespace {

using knot::Controls;
using knot::Segment;
using knot::SegmentKind;

Controls rows2(std::initializer_list<std::pair<int, int>> r) {
    Controls c{};
    int i = 0;
    for (auto [x, y] : r) {
        c[i][0] = static_cast<knot::Value>(x);
        c[i][1] = static_cast<knot::Value>(y);
        ++i;
    }
    return c;
}

} // namespace

TEST_CASE("the article's Hermite example gives its basis and reaches p1 at t = 1") {
    const Segment s =
        knot::make_segment(SegmentKind::hermite, 2, rows2({{0, 0}, {50, 100}, {10, 20}, {15, 25}}));
    CHECK(s.basis[0][0] == -75);
    CHECK(s.basis[0][1] == -155);
    CHECK(s.basis[1][0] == 115);
    CHECK(s.basis[1][1] == 235);
    CHECK(s.basis[2][0] == 10);
    CHECK(s.basis[2][1] == 20);
    CHECK(s.basis[3][0] == 0);
    CHECK(s.basis[3][1] == 0);
    knot::Value v[2];
    knot::eval_precise(s, knot::kParamOne, v);
    CHECK(v[0] == 50);
    CHECK(v[1] == 100);
    knot::eval_precise(s, 16384, v);
    CHECK(v[0] == 24); // exact 24.375
    CHECK(v[1] == 49); // exact 49.375
    CHECK(knot::eval_exact(s, 0, 16384) == 24.375);
    CHECK(knot::eval_exact(s, 1, 16384) == 49.375);
}

TEST_CASE("the article's $7fff end stops short under truncation, the precise evaluator does not") {
    const Segment s =
        knot::make_segment(SegmentKind::hermite, 2, rows2({{0, 0}, {50, 100}, {10, 20}, {15, 25}}));
    std::int32_t tr[2];
    knot::eval_truncating(s, 0x7fff, tr);
    CHECK(tr[0] == 48);
    CHECK(tr[1] == 98);
    knot::Value p[2];
    knot::eval_precise(s, 0x7fff, p);
    CHECK(p[0] == 50);
    CHECK(p[1] == 100);
}

TEST_CASE("the Bezier basis has -1 first, so p(1) is P3") {
    Controls c{};
    c[0][0] = 10;
    c[1][0] = 40;
    c[2][0] = -20;
    c[3][0] = 7;
    const Segment s = knot::make_segment(SegmentKind::bezier, 1, c);
    CHECK(s.basis[0][0] == -10 + 120 + 60 + 7);
    CHECK(s.basis[1][0] == 30 - 240 - 60);
    CHECK(s.basis[2][0] == -30 + 120);
    CHECK(s.basis[3][0] == 10);
    knot::Value v[knot::kMaxDims]{};
    knot::eval_precise(s, 0, v);
    CHECK(v[0] == 10);
    knot::eval_precise(s, knot::kParamOne, v);
    CHECK(v[0] == 7);
}

TEST_CASE("precise rounding: halves round up, also below zero") {
    // v(tau) = d + c tau with c = 1: at t = 16384 the exact value is d + 0.5.
    Controls c{};
    c[0][0] = -3; // p0
    c[1][0] = -2; // p1
    c[2][0] = 1;  // g0
    c[3][0] = 1;  // g1: a = 2p0-2p1+g0+g1 = 0, b = -3p0+3p1-2g0-g1 = 0
    const Segment s = knot::make_segment(SegmentKind::hermite, 1, c);
    CHECK(s.basis[0][0] == 0);
    CHECK(s.basis[1][0] == 0);
    CHECK(knot::eval_exact(s, 0, 16384) == -2.5);
    CHECK(knot::eval_precise_wide(s, 0, 16384) == -2);
    CHECK(knot::eval_precise_wide(s, 0, 16383) == -3);
}

TEST_CASE("a segment that leaves int16 is refused, naming the dimension and the excess") {
    // Hermite 30000 -> 32000 with steep gradients overshoots above 32767.
    Controls c{};
    c[0][0] = 0;
    c[1][0] = 0;
    c[2][0] = 0;
    c[3][0] = 0;
    c[0][1] = 30000;
    c[1][1] = 32000;
    c[2][1] = 20000;
    c[3][1] = -20000;
    const Segment basis = knot::compute_basis(SegmentKind::hermite, 2, c);
    const auto v = knot::find_range_violation(basis, knot::kValueMin, knot::kValueMax);
    CHECK(v.dim == 1);
    // The true maximum on the grid, found by brute force.
    std::int64_t best = 0;
    for (knot::Param t = 0; t <= knot::kParamOne; ++t)
        best = std::max(best, knot::eval_precise_wide(basis, 1, t));
    CHECK(v.worst == best);
    CHECK(v.excess == best - 32767);
    try {
        (void)knot::make_segment(SegmentKind::hermite, 2, c);
        FAIL("make_segment accepted an overshooting segment");
    } catch (const knot::SegmentRangeError& e) {
        CHECK(e.dim == 1);
        CHECK(e.excess == best - 32767);
        CHECK(std::string(e.what()) ==
              "segment leaves the int16 range in dimension 2: reaches " + std::to_string(best) +
                  ", " + std::to_string(best - 32767) + " above the maximum 32767");
    }
}

TEST_CASE("a segment below int16 reports the distance under -32768") {
    Controls c{};
    c[0][0] = -32000;
    c[1][0] = -32768;
    c[2][0] = -30000;
    c[3][0] = 0;
    const Segment basis = knot::compute_basis(SegmentKind::hermite, 1, c);
    std::int64_t lowest = 0;
    for (knot::Param t = 0; t <= knot::kParamOne; ++t)
        lowest = std::min(lowest, knot::eval_precise_wide(basis, 0, t));
    REQUIRE(lowest < -32768);
    CHECK_THROWS_WITH_AS(knot::make_segment(SegmentKind::hermite, 1, c),
                         ("segment leaves the int16 range in dimension 1: reaches " +
                          std::to_string(lowest) + ", " + std::to_string(-32768 - lowest) +
                          " below the minimum -32768")
                             .c_str(),
                         knot::SegmentRangeError);
}

TEST_CASE("extremes at the int16 limits are accepted") {
    Controls c{};
    c[0][0] = -32768;
    c[1][0] = 32767;
    c[2][0] = 0;
    c[3][0] = 0;
    const Segment s = knot::make_segment(SegmentKind::hermite, 1, c);
    knot::Value v[knot::kMaxDims]{};
    knot::eval_precise(s, 0, v);
    CHECK(v[0] == -32768);
    knot::eval_precise(s, knot::kParamOne, v);
    CHECK(v[0] == 32767);
}

TEST_CASE("dimension counts outside 1..kMaxDims are rejected") {
    Controls c{};
    CHECK_THROWS_AS(knot::compute_basis(SegmentKind::hermite, 0, c), std::invalid_argument);
    CHECK_THROWS_AS(knot::compute_basis(SegmentKind::hermite, knot::kMaxDims + 1, c),
                    std::invalid_argument);
}

TEST_CASE("a basis segment: given directly, range checked, evaluated like the others") {
    knot::Basis b{};
    b[1][0] = 40000; // 40000 tau^2: reaches 40000 at tau = 1
    CHECK_THROWS_AS(knot::make_basis_segment(1, b), knot::SegmentRangeError);
    b[1][0] = 1 << 19;
    CHECK_THROWS_AS(knot::make_basis_segment(1, b), std::invalid_argument);
    b[1][0] = 0;
    b[3][0] = 40000;
    CHECK_THROWS_AS(knot::make_basis_segment(1, b), std::invalid_argument);
    CHECK_THROWS_AS(knot::make_basis_segment(0, b), std::invalid_argument);
    knot::Row p0{}, p1{};
    p0[0] = -32768, p1[0] = 32767;
    const Segment s = knot::make_ramp_segment(1, p0, p1);
    CHECK(s.kind == SegmentKind::basis);
    CHECK(s.basis[1][0] == 65535);
    CHECK(s.basis[3][0] == -32768);
    knot::Value v[knot::kMaxDims];
    knot::eval_precise(s, 16384, v);
    CHECK(v[0] == -16384); // -32768 + 65535 / 4 = -16384.25
    knot::eval_precise(s, 32768, v);
    CHECK(v[0] == 32767);
    CHECK(std::string(knot::kind_name(SegmentKind::basis)) == "basis");
    CHECK_THROWS_AS(knot::compute_basis(SegmentKind::basis, 1, Controls{}), std::invalid_argument);
}
