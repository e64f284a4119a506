// `knot spline`: the article's example from the shell, and its argument errors.
#include "tests/support/files.hpp"
#include "tests/support/mini_json.hpp"

#include <doctest/doctest.h>

#include <string>

using knot::test::parse_json;
using knot::test::run_knot;

namespace {

std::string row_text(const knot::test::Json& row) {
    std::string s;
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) s += ',';
        s += std::to_string(row[i].as_int());
    }
    return s;
}

int count_lines(const std::string& s) {
    int n = 0;
    for (char c : s)
        n += c == '\n';
    return n;
}

} // namespace

TEST_CASE("knot spline: the article's Hermite example at t = 1.0") {
    const auto r = run_knot("spline hermite 0,0 50,100 10,20 15,25 --t 1.0 --json", "spline_t1");
    REQUIRE(r.status == 0);
    CHECK(r.err == "");
    const auto j = parse_json(r.out);
    CHECK(j["kind"].str == "hermite");
    REQUIRE(j["basis"].size() == 4);
    CHECK(row_text(j["basis"][0]) == "-75,-155");
    CHECK(row_text(j["basis"][1]) == "115,235");
    CHECK(row_text(j["basis"][2]) == "10,20");
    CHECK(row_text(j["basis"][3]) == "0,0");
    REQUIRE(j["samples"].size() == 1);
    const auto& s = j["samples"][0];
    CHECK(s["t"].as_int() == 32768);
    CHECK(row_text(s["precise"]) == "50,100");
    CHECK(s["truncating"].type == knot::test::Json::Type::null);
    CHECK(row_text(s["exact"]) == "50,100");
}

TEST_CASE("knot spline: t = 16384 (decimal, hex and fraction) gives the same sample") {
    for (const char* t : {"16384", "0x4000", "0.5"}) {
        CAPTURE(t);
        const auto r =
            run_knot(std::string("spline hermite 0,0 50,100 10,20 15,25 --t ") + t + " --json",
                     "spline_half");
        REQUIRE(r.status == 0);
        const auto j = parse_json(r.out);
        REQUIRE(j["samples"].size() == 1);
        const auto& s = j["samples"][0];
        CHECK(s["t"].as_int() == 16384);
        CHECK(row_text(s["precise"]) == "24,49");
        CHECK(row_text(s["truncating"]) == "24,49");
        CHECK(s["exact"][0].num == 24.375);
        CHECK(s["exact"][1].num == 49.375);
    }
}

TEST_CASE("knot spline: without --t it samples five points, 0 to 1.0") {
    const auto r = run_knot("spline bezier 0 10 20 30 --json", "spline_default_t");
    REQUIRE(r.status == 0);
    const auto j = parse_json(r.out);
    CHECK(j["kind"].str == "bezier");
    REQUIRE(j["samples"].size() == 5);
    CHECK(j["samples"][0]["t"].as_int() == 0);
    CHECK(j["samples"][4]["t"].as_int() == 32768);
    CHECK(j["samples"][2]["precise"][0].as_int() == 15);
    CHECK(j["samples"][4]["precise"][0].as_int() == 30);
}

TEST_CASE("knot spline ramp: two rows, p0 + (p1 - p0) tau^2 from its basis") {
    // As Hermite rows this would need g1 = 2 * 60000, far outside int16.
    const auto r =
        run_knot("spline ramp -30000 30000 --t 8192 --t 16384 --t 0x1 --json", "spline_ramp");
    REQUIRE(r.status == 0);
    const auto j = parse_json(r.out);
    CHECK(j["kind"].str == "ramp");
    CHECK(row_text(j["basis"][0]) == "0");
    CHECK(row_text(j["basis"][1]) == "60000");
    CHECK(row_text(j["basis"][2]) == "0");
    CHECK(row_text(j["basis"][3]) == "-30000");
    REQUIRE(j["samples"].size() == 3);
    CHECK(j["samples"][0]["precise"][0].as_int() == -26250); // -30000 + 60000 / 16
    CHECK(j["samples"][1]["precise"][0].as_int() == -15000); // -30000 + 60000 / 4
    // 60000 / 2^30 = 0.0000559: rounds to the start value.
    CHECK(j["samples"][2]["precise"][0].as_int() == -30000);
}

TEST_CASE("knot spline: malformed arguments exit 2 with one line on stderr") {
    struct Case {
        const char* args;
        const char* needle;
    };
    const Case cases[] = {
        {"spline hermite 0,0 50,100 10,20", "knot: expected 4 rows for hermite, got 3"},
        {"spline ramp 0 1 2", "knot: expected 2 rows for ramp, got 3"},
        {"spline ramp 0", "knot: expected 2 rows for ramp, got 1"},
        {"spline bezier 1 2 3 4 5", "knot: expected 4 rows for bezier, got 5"},
        {"spline hermit 0,0 50,100 10,20 15,25", "knot: unknown segment kind 'hermit'"},
        {"spline hermite 0,0 50,x 10,20 15,25", "knot: bad row '50,x': 'x' is not a whole number"},
        {"spline hermite 0,0 50,40000 10,20 15,25",
         "knot: bad row '50,40000': 40000 is outside the int16 range -32768..32767"},
        {"spline hermite 0,0 50,100 10,20 15,25 --t 40000",
         "knot: bad t '40000': expected 0..32768"},
        {"spline hermite 0,0 50 10,20 15,25", "knot: row 2 has 1 value, row 1 has 2"},
        // A fraction's range is checked as written, exactly: just above 1 is
        // above 1 (through a double it rounded to 1.0), too many digits say so.
        {"spline hermite 0 1 2 3 --t 1.0000000000001",
         "knot: bad t '1.0000000000001': expected 0..32768"},
        {"spline hermite 0 1 2 3 --t 1.00000000000000000001",
         "knot: bad t '1.00000000000000000001': at most 14 significant digits and 30 after the "
         "point"},
        {"spline hermite 0,0 50,100 10,20 15,25 --bogus", "knot: unknown option '--bogus'"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot(c.args, "spline_bad");
        CHECK(r.status == 2);
        CHECK(r.out == "");
        CHECK(count_lines(r.err) == 1);
        CHECK(r.err.rfind(c.needle, 0) == 0);
    }
}

TEST_CASE("knot spline: an overshooting segment exits 1 naming dimension 1") {
    const auto r = run_knot("spline hermite 30000 32000 20000 -20000", "spline_overshoot");
    CHECK(r.status == 1);
    CHECK(r.out == "");
    CHECK(r.err == "knot: segment leaves the int16 range in dimension 1: reaches 36111, "
                   "3344 above the maximum 32767\n");
}

TEST_CASE("knot spline: the text table of the article's example") {
    const auto r = run_knot("spline hermite 0,0 50,100 10,20 15,25 --t 0.5 --t 1.0", "spline_text");
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    CHECK(r.out ==
          "hermite segment, 2 dimensions\n"
          "basis matrix (computed once):\n"
          "  a       -75     -155\n"
          "  b       115      235\n"
          "  c        10       20\n"
          "  d         0        0\n"
          "      t tau        precise                  truncating               exact\n"
          "  16384 0.5        24 49                    24 49                    24.375 49.375\n"
          "  32768 1          50 100                   - (only t <= 32767)      50 100\n");
}

TEST_CASE("knot spline: a bare --t 1 is refused as ambiguous; 1.0 and 0x1 say which is meant") {
    const auto r = run_knot("spline hermite 0,0 50,100 10,20 15,25 --t 1", "spline_t_ambiguous");
    CHECK(r.status == 2);
    CHECK(r.out == "");
    CHECK(r.err == "knot: ambiguous t '1': write 1.0 for the end of the segment (32768) or 0x1 for "
                   "raw 1/32768 "
                   "(see knot spline --help)\n");
    CHECK(run_knot("spline hermite 0,0 50,100 10,20 15,25 --t 1.0", "spline_t_one").status == 0);
    const auto help = run_knot("spline --help", "spline_help");
    CHECK(help.out.find("truncating: the classic 68000-style shift-truncate Horner") !=
          std::string::npos);
    CHECK(help.out.find("A bare 1 is refused") != std::string::npos);
    CHECK(help.out.find("--t T") != std::string::npos);
}
