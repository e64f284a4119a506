// .rocket XML: the Qt editor's format written exactly, both editors' formats
// read back, and every malformed file one error naming line and column.
#include "tools/rocket_xml.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace knot;
using namespace knot::cli;

TEST_CASE("the Qt editor's format, written") {
    const std::vector<RocketTrack> tracks = {{"cam.x", {{0, 1.5f, 0}, {12, -0.1f, 3}}, ""},
                                             {"a&b\"<c>", {}, ""}};
    CHECK(write_rocket_xml(tracks, 100) ==
          "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<sync rows=\"100\">\n"
          " <tracks>\n"
          "  <track name=\"cam.x\">\n"
          "   <key row=\"0\" value=\"1.5\" interpolation=\"0\"/>\n"
          "   <key row=\"12\" value=\"-0.1\" interpolation=\"3\"/>\n"
          "  </track>\n"
          "  <track name=\"a&amp;b&quot;&lt;c&gt;\">\n"
          "  </track>\n"
          " </tracks>\n"
          "</sync>\n");
}

TEST_CASE("written projects read back to the same floats") {
    const std::vector<RocketTrack> tracks = {
        {"x", {{0, 0.1f, 1}, {3, 3.4028235e38f, 2}, {7, -1e-30f, 0}}, ""},
        {"a&b", {{1, 2.0f, 3}}, ""}};
    RocketProject p;
    std::string err;
    REQUIRE(read_rocket_xml(write_rocket_xml(tracks, 50), "t.rocket", p, err));
    CHECK(p.rows == 50);
    REQUIRE(p.tracks.size() == 2);
    CHECK(p.tracks[0].keys == tracks[0].keys);
    CHECK(p.tracks[1].name == "a&b");
    CHECK(p.tracks[1].keys == tracks[1].keys);
    // Each track knows its file and line, for the messages of import-rocket.
    CHECK(p.tracks[0].origin == "t.rocket:4");
    CHECK(p.tracks[1].origin == "t.rocket:9");
    // A value too small for a float is 0, as the editor's float would be.
    REQUIRE(read_rocket_xml("<tracks><track name=\"a\"><key row=\"1\" value=\"-1e-50\" "
                            "interpolation=\"0\"/></track></tracks>",
                            "t.rocket", p, err));
    CHECK(p.tracks[0].keys == std::vector<RocketKey>{{1, 0.0f, 0}});
}

TEST_CASE("RocketEditor before 2014: <tracks> at the root, keys unsorted") {
    const std::string text = "<?xml version=\"1.0\"?>\n"
                             "<tracks rows=\"10000\" startRow=\"0\" endRow=\"10000\" "
                             "rowsPerBeat=\"4\" beatsPerMin=\"120\">\n"
                             "\t<track name=\"fade\" folded=\"0\" color=\"ffb27474\">\n"
                             "\t\t<key row=\"8\" value=\"1.000000\" interpolation=\"1\" />\n"
                             "\t\t<key row=\"0\" value=\"0.000000\" interpolation=\"2\" />\n"
                             "\t</track>\n"
                             "</tracks>\n";
    RocketProject p;
    std::string err;
    REQUIRE(read_rocket_xml(text, "e.rocket", p, err));
    CHECK(p.rows == 10000);
    CHECK(p.rows_per_beat == 4);
    CHECK(p.bpm == 120);
    REQUIRE(p.tracks.size() == 1);
    CHECK(p.tracks[0].keys == std::vector<RocketKey>{{0, 0.0f, 2}, {8, 1.0f, 1}});
}

TEST_CASE("a project RocketEditor saved: <rootElement> around <tracks>, marks beside them") {
    // The bytes emoon/rocket 68a18d8 (Linux, SDL2) wrote on Ctrl+Shift+S, cut to
    // two tracks: mxml breaks long tags, and values have six decimals.
    const std::string text =
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
        "<rootElement>\n"
        "\t<bookmark row=\"7\" />\n"
        "\t<loopmark row=\"9\" />\n"
        "\t<loopmark row=\"13\" />\n"
        "<tracks rows=\"10000\" startRow=\"0\" endRow=\"10000\" rowsPerBeat=\"8\"\n"
        "beatsPerMin=\"125\">\n"
        "\t<track name=\"fade\" folded=\"0\" muteKeyCount=\"0\" color=\"ffb27474\">\n"
        "\t\t<key row=\"10\" value=\"0.250000\" interpolation=\"3\" />\n"
        "\t\t<key row=\"91\" value=\"1.898438\" interpolation=\"2\" />\n"
        "\t</track>\n"
        "\t<track name=\"light.dir.x\" folded=\"0\" muteKeyCount=\"0\"\n"
        "color=\"ffb28050\" />\n"
        "</tracks>\n"
        "\t</rootElement>\n";
    RocketProject p;
    std::string err;
    REQUIRE_MESSAGE(read_rocket_xml(text, "ed.rocket", p, err), err);
    CHECK(p.rows == 10000);
    CHECK(p.rows_per_beat == 8);
    CHECK(p.bpm == 125);
    REQUIRE(p.tracks.size() == 2);
    CHECK(p.tracks[0].name == "fade");
    CHECK(p.tracks[0].keys == std::vector<RocketKey>{{10, 0.25f, 3}, {91, 1.898438f, 2}});
    CHECK(p.tracks[1].name == "light.dir.x");
    CHECK(p.tracks[1].keys.empty());
}

TEST_CASE("the Qt editor's extras (bookmarks) are ignored") {
    RocketProject p;
    std::string err;
    REQUIRE(read_rocket_xml("<sync rows=\"8\"><tracks><track name=\"a\"><key row=\"1\" "
                            "value=\"+2\" interpolation=\"0\"/></track></tracks>"
                            "<bookmarks><bookmark row=\"3\"/></bookmarks></sync>",
                            "q.rocket", p, err));
    REQUIRE(p.tracks.size() == 1);
    CHECK(p.tracks[0].keys == std::vector<RocketKey>{{1, 2.0f, 0}});
}

TEST_CASE("malformed projects: one error with line and column") {
    const auto error = [](const std::string& text) {
        RocketProject p;
        std::string err;
        CHECK_FALSE(read_rocket_xml(text, "bad.rocket", p, err));
        CHECK(p.tracks.empty());
        return err;
    };
    CHECK(error("<sync>\n <tracks>\n  <track name=\"a\">\n </tracks>") ==
          "bad.rocket:4:4: error: malformed XML: mismatched tag (expected a Rocket project file)");
    CHECK(error("") == "bad.rocket:1:1: error: malformed XML: no element found (expected a "
                       "Rocket project file)");
    CHECK(error("<song/>") == "bad.rocket:1:1: error: root element <song> (expected <sync> "
                              "(Rocket's Qt editor) or <rootElement> (RocketEditor))");
    CHECK(
        error("<sync rows=\"8\"/>") ==
        "bad.rocket:1:1: error: no <tracks> element (expected <sync><tracks>...</tracks></sync>)");
    CHECK(error("<sync><tracks>\n<track name=\"a\">\n  <key row=\"1\" value=\"x\" "
                "interpolation=\"0\"/></track></tracks></sync>") ==
          "bad.rocket:3:3: error: <key> value=\"x\" is not a number (expected a decimal "
          "number like -1.25)");
    CHECK(error("<tracks><track name=\"a\"><key row=\"1\" value=\"nan\" "
                "interpolation=\"0\"/></track></tracks>") ==
          "bad.rocket:1:25: error: <key> value=\"nan\" is not a finite number (expected a "
          "decimal number like -1.25)");
    // Finite, but too large for a float: said so.
    for (const char* v : {"1e39", "-1e39"})
        CHECK(error(std::string("<tracks><track name=\"a\"><key row=\"1\" value=\"") + v +
                    "\" interpolation=\"0\"/></track></tracks>") ==
              std::string("bad.rocket:1:25: error: <key> value=\"") + v +
                  "\" is outside a float's range (expected a Rocket value: a 32-bit float)");
    CHECK(error("<tracks><track name=\"a\"><key row=\"-1\" value=\"1\" "
                "interpolation=\"0\"/></track></tracks>") ==
          "bad.rocket:1:25: error: <key> row=\"-1\" is not a whole number in range (expected 0 "
          ".. 2147483647)");
    CHECK(error("<tracks><track name=\"a\"><key row=\"1\" value=\"1\" "
                "interpolation=\"4\"/></track></tracks>") ==
          "bad.rocket:1:25: error: <key> interpolation=\"4\" is not a whole number in range "
          "(expected 0 .. 3)");
    CHECK(error("<tracks><track name=\"a\"><key row=\"1\" value=\"1\"/></track></tracks>") ==
          "bad.rocket:1:25: error: <key> without interpolation= (expected interpolation=\"0 .. "
          "3\")");
    CHECK(error("<tracks><track name=\"a\"><key row=\"1\" value=\"1\" interpolation=\"0\"/>"
                "<key row=\"1\" value=\"2\" interpolation=\"0\"/></track></tracks>") ==
          "bad.rocket:1:67: error: track 'a' has two keys on row 1 (expected one key a row)");
    CHECK(error("<tracks><track name=\"a\"/><track name=\"a\"/></tracks>") ==
          "bad.rocket:1:26: error: duplicate track 'a', first on line 1 (expected each track "
          "once)");
    CHECK(error("<tracks>\n<track name=\"a\"/>\n<track name=\"b\"/>\n  <track name=\"a\"/>\n"
                "</tracks>") ==
          "bad.rocket:4:3: error: duplicate track 'a', first on line 2 (expected each track "
          "once)");
    CHECK(error("<tracks><track/></tracks>") ==
          "bad.rocket:1:9: error: <track> without a name (expected <track name=\"NAME\">)");
    CHECK(error("<tracks rowsPerBeat=\"0\"/>") ==
          "bad.rocket:1:1: error: <tracks> rowsPerBeat=\"0\" is not a whole number in range "
          "(expected 1 .. 256)");
}
