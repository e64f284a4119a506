// The JSON writer: commas between items at every depth, keys quoted, strings
// escaped as RFC 8259 requires, numbers as the shortest round-trip text and
// non-finite doubles as null. Each expected text is written out by hand.
#include "tools/json_writer.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <string>

using knot::cli::format_double;
using knot::cli::json_quote;
using knot::cli::JsonWriter;

TEST_CASE("json_quote escapes quotes, backslashes and control characters, nothing else") {
    CHECK(json_quote("") == "\"\"");
    CHECK(json_quote("title.camera.pos") == "\"title.camera.pos\"");
    CHECK(json_quote("a\"b\\c") == "\"a\\\"b\\\\c\"");
    CHECK(json_quote("\b\f\n\r\t") == "\"\\b\\f\\n\\r\\t\"");
    CHECK(json_quote(std::string("\x01\x1f", 2)) == "\"\\u0001\\u001f\"");
    CHECK(json_quote(std::string("nul\0!", 5)) == std::string("\"nul\\u0000!\""));
    CHECK(json_quote("/ \x7f") == "\"/ \x7f\""); // '/' and DEL need no escape
    CHECK(json_quote("gr\xc3\xbc\xc3\x9f") == "\"gr\xc3\xbc\xc3\x9f\""); // UTF-8 passes through
}

TEST_CASE("JsonWriter: nested objects and arrays with commas only between items") {
    JsonWriter j;
    j.begin_object().member("a", 1).key("b").begin_array();
    j.begin_array().end_array();
    j.begin_object().end_object();
    j.value(-7).value(true).value(false).null().value("x");
    j.end_array()
        .key("c")
        .begin_object()
        .member("d", std::int64_t{-9000000000})
        .end_object()
        .end_object();
    CHECK(j.text() == "{\"a\":1,\"b\":[[],{},-7,true,false,null,\"x\"],\"c\":{\"d\":-9000000000}}");
}

TEST_CASE("JsonWriter: keys are escaped like strings; a value after a key takes no comma") {
    JsonWriter j;
    j.begin_object().member("say \"hi\"", std::string("line\nbreak")).member("n", 0).end_object();
    CHECK(j.text() == "{\"say \\\"hi\\\"\":\"line\\nbreak\",\"n\":0}");
}

TEST_CASE("JsonWriter: doubles in their shortest round-trip form, non-finite ones as null") {
    CHECK(format_double(24.375) == "24.375");
    CHECK(format_double(50.0) == "50");
    CHECK(format_double(0.1) == "0.1");
    CHECK(format_double(-1.0 / 3.0) == "-0.3333333333333333");
    JsonWriter j;
    j.begin_array()
        .value(0.5)
        .value(1e300)
        .value(std::numeric_limits<double>::infinity())
        .value(-std::numeric_limits<double>::infinity())
        .value(std::numeric_limits<double>::quiet_NaN())
        .end_array();
    CHECK(j.text() == "[0.5,1e+300,null,null,null]");
}
