// The JSON writer of json_writer.hpp.
#include "tools/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace knot::cli {

std::string format_double(double v) {
    char buf[64];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    if (ec != std::errc{}) return "nan";
    return std::string(buf, p);
}

std::string json_quote(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\b':
            out += "\\b";
            break;
        case '\f':
            out += "\\f";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                out += buf;
            } else {
                out += c;
            }
        }
    }
    return out + "\"";
}

void JsonWriter::separate() {
    if (after_key_) {
        after_key_ = false;
        return;
    }
    if (!has_items_.empty()) {
        if (has_items_.back()) out_ += ',';
        has_items_.back() = true;
    }
}

JsonWriter& JsonWriter::raw(std::string_view token) {
    separate();
    out_ += token;
    return *this;
}

JsonWriter& JsonWriter::open(char c) {
    separate();
    out_ += c;
    has_items_.push_back(false);
    return *this;
}

JsonWriter& JsonWriter::close(char c) {
    out_ += c;
    has_items_.pop_back();
    return *this;
}

JsonWriter& JsonWriter::begin_object() {
    return open('{');
}
JsonWriter& JsonWriter::end_object() {
    return close('}');
}
JsonWriter& JsonWriter::begin_array() {
    return open('[');
}
JsonWriter& JsonWriter::end_array() {
    return close(']');
}

JsonWriter& JsonWriter::key(std::string_view name) {
    separate();
    out_ += json_quote(name);
    out_ += ':';
    after_key_ = true;
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
    return raw(json_quote(s));
}
JsonWriter& JsonWriter::value(bool b) {
    return raw(b ? "true" : "false");
}
JsonWriter& JsonWriter::value(double d) {
    return std::isfinite(d) ? raw(format_double(d)) : null();
}

} // namespace knot::cli
