// The GLM float reference agrees with the fixed-point precise evaluator to
// within float error, for both kinds: proves the argument orders are right.
#include "splines/segment.hpp"
#include "tools/glm_reference.hpp"

#include <doctest/doctest.h>

#include <cmath>

TEST_CASE("GLM hermite and bezier references match the exact cubic") {
    knot::Controls rows{};
    rows[0][0] = 0;
    rows[1][0] = 50;
    rows[2][0] = 10;
    rows[3][0] = 15;
    // The article's worked example, dimension 0, at t = 0.5: 24.375.
    CHECK(knot::reference::eval(knot::SegmentKind::hermite, rows, 0, 0.5f) == 24.375f);
    CHECK(knot::reference::eval(knot::SegmentKind::hermite, rows, 0, 1.0f) == 50.0f);
    CHECK(knot::reference::eval(knot::SegmentKind::bezier, rows, 0, 1.0f) == 15.0f);
    CHECK(knot::reference::eval(knot::SegmentKind::bezier, rows, 0, 0.0f) == 0.0f);
    for (int kind = 0; kind < 2; ++kind) {
        const auto k = kind ? knot::SegmentKind::bezier : knot::SegmentKind::hermite;
        const knot::Segment s = knot::compute_basis(k, 1, rows);
        double worst = 0;
        for (knot::Param t = 0; t <= knot::kParamOne; t += 64)
            worst = std::max(worst, std::fabs(knot::eval_exact(s, 0, t) -
                                              knot::reference::eval(k, rows, 0, t / 32768.0f)));
        CHECK(worst < 1e-4);
    }
}
