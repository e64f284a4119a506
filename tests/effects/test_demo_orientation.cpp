// The demo's orientation tracks: at least one object tumbles through several
// orientations, squad's angular velocity is continuous at every interior key
// where slerp's jumps, and the two paths show different pictures between keys.
#include "demo_fixture.hpp"
#include "splines/orientation.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace knot;

namespace {

double jump(const Track& t, Frame key, EvalMode mode) {
    const std::array<double, 3> a = angular_velocity(t, key - 1, mode),
                                b = angular_velocity(t, key, mode);
    return std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
}

} // namespace

TEST_CASE(
    "the demo tumbles an object through several orientations, smooth at every key in spline mode") {
    const TrackSet& set = test::default_tracks();
    int orientation_tracks = 0;
    for (const TrackRequirement& r : demo_requirements()) {
        if (!r.orientation) continue;
        ++orientation_tracks;
        CAPTURE(r.name);
        const Track& t = set.tracks[static_cast<std::size_t>(set.find(r.name))];
        CHECK(t.orientation);
        CHECK(t.keys.size() >= 5);
        for (std::size_t i = 1; i + 1 < t.keys.size(); ++i) {
            CAPTURE(t.keys[i].frame);
            const double lin = jump(t, t.keys[i].frame, EvalMode::linear);
            const double spl = jump(t, t.keys[i].frame, EvalMode::spline);
            CHECK(lin >
                  0.1); // slerp visibly snaps to a new axis or speed: a tenth of a degree per frame
            CHECK(spl <= lin / 4);
        }
    }
    CHECK(orientation_tracks >= 1);
}

TEST_CASE("between keys the linear and the spline tumble are different pictures") {
    const int changed = test::differing_pixels(*test::render(2380, EvalMode::linear),
                                               *test::render(2380, EvalMode::spline));
    CHECK(changed > 1000);
}
