// Every case of tests/splines/segments.json (the fixed-point segment contract's
// reference vectors, copied from the steering side so a clone is self-contained).
#include "splines/segment.hpp"
#include "tests/support/files.hpp"
#include "tests/support/mini_json.hpp"

#include <doctest/doctest.h>

TEST_CASE("segments.json: basis, precise and truncating values of every case") {
    const auto doc = knot::test::parse_json(
        knot::test::read_file(std::string(KNOT_TEST_DATA_DIR) + "/splines/segments.json"));
    const auto& cases = doc["cases"];
    REQUIRE(cases.size() >= 100);
    int checked = 0;
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        const auto& c = cases[ci];
        CAPTURE(ci);
        const auto kind =
            c["kind"].str == "hermite" ? knot::SegmentKind::hermite : knot::SegmentKind::bezier;
        REQUIRE((c["kind"].str == "hermite" || c["kind"].str == "bezier"));
        const int dims = static_cast<int>(c["points"][0].size());
        knot::Controls rows{};
        for (int r = 0; r < 4; ++r)
            for (int d = 0; d < dims; ++d)
                rows[r][d] = static_cast<knot::Value>(c["points"][r][d].as_int());
        const knot::Segment s = knot::make_segment(kind, dims, rows);
        for (int r = 0; r < 4; ++r)
            for (int d = 0; d < dims; ++d)
                CHECK(s.basis[r][d] == c["basis"][r][d].as_int());
        for (const auto& sample : c["precise"].arr) {
            const auto t = static_cast<knot::Param>(sample[0].as_int());
            knot::Value v[knot::kMaxDims];
            knot::eval_precise(s, t, v);
            for (int d = 0; d < dims; ++d) {
                CAPTURE(t);
                CHECK(v[d] == sample[1][d].as_int());
                ++checked;
            }
        }
        for (const auto& sample : c["truncating"].arr) {
            const auto t = static_cast<knot::Param>(sample[0].as_int());
            std::int32_t v[knot::kMaxDims];
            knot::eval_truncating(s, t, v);
            for (int d = 0; d < dims; ++d) {
                CAPTURE(t);
                CHECK(v[d] == sample[1][d].as_int());
                ++checked;
            }
        }
    }
    CHECK(checked > 5000);
}
