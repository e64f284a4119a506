// The Rocket protocol codec, byte for byte: the greetings, GET_TRACK and
// SET_ROW as knot sends them, every editor command decoded only when whole,
// and each kind of garbage named.
#include "tools/rocket_protocol.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

using namespace knot::rocket;
using Bytes = std::vector<std::uint8_t>;

namespace {

Bytes text(const std::string& s) {
    return {s.begin(), s.end()};
}

} // namespace

TEST_CASE("knot's greeting is the 19 bytes of rocket's client") {
    Bytes out;
    append_greeting(out);
    CHECK(out == text("hello, synctracker!"));
    CHECK(out.size() == 19);
}

TEST_CASE("GET_TRACK: 2, big-endian length, the name without a NUL") {
    Bytes out;
    append_get_track("cam.x", out);
    CHECK(out == Bytes{2, 0, 0, 0, 5, 'c', 'a', 'm', '.', 'x'});
    out.clear();
    append_get_track(std::string(300, 'a'), out);
    CHECK(out.size() == 305);
    CHECK(Bytes(out.begin(), out.begin() + 5) == Bytes{2, 0, 0, 1, 44});
    CHECK_THROWS_AS(append_get_track("", out), std::length_error);
    CHECK_THROWS_AS(append_get_track(std::string(1025, 'a'), out), std::length_error);
}

TEST_CASE("SET_ROW from knot: 3 and the big-endian row") {
    Bytes out;
    append_set_row(0x01020304, out);
    CHECK(out == Bytes{3, 1, 2, 3, 4});
}

TEST_CASE("the editor's greeting: 12 bytes, checked as they come") {
    CHECK(check_greeting(text("hello, d")) == GreetingStatus::need_more);
    CHECK(check_greeting(text("hello, demo!")) == GreetingStatus::ok);
    CHECK(check_greeting(text("hello, demo!\x03")) == GreetingStatus::ok);
    CHECK(check_greeting(text("HELLO")) == GreetingStatus::wrong);
    CHECK(check_greeting(text("hello, synctracker!")) == GreetingStatus::wrong);
}

TEST_CASE("SET_KEY decodes only when all 14 bytes are there") {
    // track 1, row 258, 1.5f = 0x3FC00000, type 2
    const Bytes b = {0, 0, 0, 0, 1, 0, 0, 1, 2, 0x3F, 0xC0, 0, 0, 2};
    for (std::size_t n = 0; n < b.size(); ++n)
        CHECK(decode_command({b.data(), n}, 2).status == Decoded::Status::need_more);
    const Decoded d = decode_command(b, 2);
    REQUIRE(d.status == Decoded::Status::command);
    CHECK(d.size == 14);
    CHECK(d.command.command == Command::set_key);
    CHECK(d.command.track == 1);
    CHECK(d.command.row == 258);
    CHECK(d.command.value == 1.5f);
    CHECK(d.command.type == 2);
}

TEST_CASE("DELETE_KEY, SET_ROW, PAUSE and SAVE_TRACKS") {
    Decoded d = decode_command(Bytes{1, 0, 0, 0, 0, 0, 1, 0, 0}, 1);
    REQUIRE(d.status == Decoded::Status::command);
    CHECK(d.size == 9);
    CHECK(d.command.command == Command::delete_key);
    CHECK(d.command.row == 65536);
    d = decode_command(Bytes{3, 0, 0, 0, 42, 9, 9}, 0);
    REQUIRE(d.status == Decoded::Status::command);
    CHECK(d.size == 5);
    CHECK(d.command.command == Command::set_row);
    CHECK(d.command.row == 42);
    d = decode_command(Bytes{4, 1}, 0);
    CHECK(d.command.paused);
    CHECK(d.size == 2);
    d = decode_command(Bytes{4, 0}, 0);
    CHECK_FALSE(d.command.paused);
    d = decode_command(Bytes{5}, 0);
    CHECK(d.command.command == Command::save_tracks);
    CHECK(d.size == 1);
    CHECK(decode_command(Bytes{}, 0).status == Decoded::Status::need_more);
}

TEST_CASE("garbage: each kind named") {
    Decoded d = decode_command(Bytes{9}, 1);
    CHECK(d.status == Decoded::Status::garbage);
    CHECK(d.error == "unknown command byte 9");
    d = decode_command(Bytes{2, 0, 0, 0, 1, 'a'}, 1); // GET_TRACK never comes from the editor
    CHECK(d.error == "unknown command byte 2");
    d = decode_command(Bytes{0, 0, 0, 0, 0, 0, 0, 0, 7, 0, 0, 0, 0, 4}, 1);
    CHECK(d.status == Decoded::Status::garbage);
    CHECK(d.error == "key type 4 at row 7 (types are 0 .. 3)");
    d = decode_command(Bytes{0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 3);
    CHECK(d.error == "key for track index 3, but only 3 tracks were asked for");
    d = decode_command(Bytes{1, 0, 0, 0, 1, 0, 0, 0, 0}, 1);
    CHECK(d.error == "key for track index 1, but only 1 track was asked for");
    d = decode_command(Bytes{0, 0, 0, 0, 0, 0, 0, 0, 1, 0x7F, 0xC0, 0, 0, 1}, 1); // NaN
    CHECK(d.error == "key value is not a finite number at row 1");
}
