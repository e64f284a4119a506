// How far a sampled frame is from the true curve, over every frame of the
// demo's own tracks (effects/demo.tracks): a straight line (and linear mode)
// is the line rounded once, within 0.5 LSB; a curve is evaluated at t rounded
// to the nearest 1/32768, within 0.5 + max|v'(tau)| / 65536 LSB.
#include "splines/track.hpp"
#include "splines/track_file.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace knot;

namespace {

TrackSet demo_tracks() {
    const std::string text =
        knot::test::read_file(std::string(KNOT_TEST_DATA_DIR) + "/../effects/demo.tracks");
    ParsedTracks p = parse_track_file(text, "demo.tracks");
    REQUIRE(p.ok());
    return p.set;
}

} // namespace

TEST_CASE("over the demo's tracks, lines are within 0.5 LSB and curves within their bound") {
    const TrackSet set = demo_tracks();
    REQUIRE(set.tracks.size() >= 20);
    double worst_line = 0, worst_curve = 0;
    long frames = 0;
    for (const Track& t : set.tracks)
        for (std::size_t i = 0; i + 1 < t.keys.size() && !t.orientation; ++i) {
            // (orientation tracks slerp and squad: test_orientation.cpp)
            const SegmentShape shape = interp_info(t.keys[i].interp).shape;
            if (shape == SegmentShape::hold) continue;
            const Frame f0 = t.keys[i].frame, f1 = t.keys[i + 1].frame;
            const double len = f1 - f0;
            for (Frame f = f0; f < f1; ++f) {
                const double along = f - f0, tau = along / len;
                const TrackValue lin = sample(t, f, EvalMode::linear);
                const TrackValue spl = sample(t, f, EvalMode::spline);
                ++frames;
                for (int d = 0; d < t.dims; ++d) {
                    const auto du = static_cast<std::size_t>(d);
                    const double p0 = t.resolved[i][du], p1 = t.resolved[i + 1][du];
                    // The line, exactly: integers below 2^53 and one division.
                    const double line = p0 + (p1 - p0) * along / len;
                    CAPTURE(t.name);
                    CAPTURE(f);
                    CHECK(lin[du] == static_cast<std::int32_t>(std::floor(line + 0.5)));
                    worst_line = std::max(worst_line, std::fabs(lin[du] - line));
                    if (shape == SegmentShape::line) {
                        CHECK(spl[du] == lin[du]);
                        continue;
                    }
                    const auto& b = t.segments[i].basis;
                    const double a3 = b[0][du], b2 = b[1][du], c1 = b[2][du], d0 = b[3][du];
                    const double exact =
                        (t.angle ? p0 : 0) + ((a3 * tau + b2) * tau + c1) * tau + d0;
                    // max |v'(tau)| on [0,1] <= |3a| + |2b| + |c|.
                    const double bound =
                        0.5 + (3 * std::fabs(a3) + 2 * std::fabs(b2) + std::fabs(c1)) / 65536.0;
                    const double err = std::fabs(spl[du] - exact);
                    CHECK(err <= bound + 1e-9);
                    worst_curve = std::max(worst_curve, err);
                }
            }
        }
    CHECK(frames > 1000);
    MESSAGE("demo tracks: " << frames << " frames; worst line error " << worst_line
                            << " LSB, worst curve error " << worst_curve << " LSB");
}
