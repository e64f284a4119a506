// The float reference for segments, built on GLM: what the fixed-point
// evaluators are compared against in the tests and raced against in the bench.
// Never used for a pixel.
#pragma once

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtx/spline.hpp>

#include "splines/segment.hpp"

namespace knot::reference {

// glm::hermite takes (point, tangent, point, tangent, s): note the order
// differs from the article's rows p0, p1, g0, g1.
inline glm::vec4 hermite(const glm::vec4& p0, const glm::vec4& p1, const glm::vec4& g0,
                         const glm::vec4& g1, float s) {
    return glm::hermite(p0, g0, p1, g1, s);
}

// Bezier through glm::cubic, which wants polynomial coefficients a, b, c, d,
// not control points: convert with the (corrected) Bezier basis first.
inline glm::vec4 bezier(const glm::vec4& P0, const glm::vec4& P1, const glm::vec4& P2,
                        const glm::vec4& P3, float s) {
    const glm::vec4 a = -P0 + 3.0f * P1 - 3.0f * P2 + P3;
    const glm::vec4 b = 3.0f * P0 - 6.0f * P1 + 3.0f * P2;
    const glm::vec4 c = -3.0f * P0 + 3.0f * P1;
    return glm::cubic(a, b, c, P0, s);
}

// One dimension of a knot::Controls row set as a float segment value.
inline float eval(SegmentKind kind, const Controls& rows, int dim, float s) {
    auto v = [&](int r) { return glm::vec4(static_cast<float>(rows[r][dim])); };
    const glm::vec4 out = kind == SegmentKind::hermite ? hermite(v(0), v(1), v(2), v(3), s)
                                                       : bezier(v(0), v(1), v(2), v(3), s);
    return out.x;
}

} // namespace knot::reference
