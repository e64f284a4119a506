// File names in messages: plain names as they are, the rest quoted with C
// escapes, so a name never splits a message's line or speaks to the terminal.
#include "splines/shown_path.hpp"

#include <doctest/doctest.h>

#include <string>

using knot::one_line;
using knot::shown_path;

TEST_CASE("shown_path: plain names (UTF-8, spaces, backslashes included) stay as they are") {
    CHECK(shown_path("out/frames") == "out/frames");
    CHECK(shown_path("") == "");
    CHECK(shown_path("my tracks/caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8E\xB5.tracks") ==
          "my tracks/caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8E\xB5.tracks");
    CHECK(shown_path("a\\nb'c") == "a\\nb'c"); // a backslash and an n, not a newline
    CHECK(shown_path("x\"y") == "x\"y");       // a quote inside a plain name
}

TEST_CASE("shown_path: control bytes and bytes that are not UTF-8 are escaped inside quotes") {
    CHECK(shown_path("a\nb") == "\"a\\nb\"");
    CHECK(shown_path("t\tr\r") == "\"t\\tr\\r\"");
    CHECK(shown_path("\x1b[31mred") == "\"\\x1b[31mred\"");
    CHECK(shown_path(std::string("nul\0x", 5)) == "\"nul\\x00x\"");
    CHECK(shown_path("del\x7f") == "\"del\\x7f\"");
    CHECK(shown_path("c1\xC2\x9B") == "\"c1\\xc2\\x9b\"");            // U+009B, the 8-bit CSI
    CHECK(shown_path("bad\xFFz") == "\"bad\\xffz\"");                 // never in UTF-8
    CHECK(shown_path("cut\xE2\x82") == "\"cut\\xe2\\x82\"");          // a sequence cut short
    CHECK(shown_path("long\xC0\xAF") == "\"long\\xc0\\xaf\"");        // an overlong '/'
    CHECK(shown_path("sur\xED\xA0\x80") == "\"sur\\xed\\xa0\\x80\""); // a UTF-16 surrogate
    // Characters that turn or break the line: a right-to-left override
    // (U+202E) would print "gpj.exe" as "exe.jpg"; U+2028 is a line separator.
    CHECK(shown_path("a\xE2\x80\xAEgpj.exe") == "\"a\\xe2\\x80\\xaegpj.exe\"");
    CHECK(shown_path("l\xE2\x80\xA8m") == "\"l\\xe2\\x80\\xa8m\"");
    CHECK(shown_path("i\xE2\x81\xA6j") == "\"i\\xe2\\x81\\xa6j\""); // U+2066, an isolate
    CHECK(shown_path("\xEF\xBB\xBF"
                     "bom") == "\"\\xef\\xbb\\xbfbom\"");
    CHECK(shown_path("\xE2\x80\x8Czw") == "\xE2\x80\x8Czw"); // U+200C, a joiner: prints as is
    // Inside the quotes a quote and a backslash are escaped, so the text reads back.
    CHECK(shown_path("q\"\\\n") == "\"q\\\"\\\\\\n\"");
    // A plain name that starts with a quote is quoted, so none passes for a quoted one.
    CHECK(shown_path("\"a\\nb\"") == "\"\\\"a\\\\nb\\\"\"");
    // UTF-8 beside an escape stays as it is.
    CHECK(shown_path("\xC3\xA9\n") == "\"\xC3\xA9\\n\"");
}

TEST_CASE("one_line: escapes the same bytes, quotes nothing") {
    CHECK(one_line("--texture 'a\nb': expected NAME=FILE.png") ==
          "--texture 'a\\nb': expected NAME=FILE.png");
    CHECK(one_line("cannot write \"a\\nb\": x") == "cannot write \"a\\nb\": x");
    CHECK(one_line("\x1b]0;title\x07") == "\\x1b]0;title\\x07");
    CHECK(one_line("caf\xC3\xA9") == "caf\xC3\xA9");
}
