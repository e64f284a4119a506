// One small JSON writer for every command that prints JSON (bench, spline,
// tracks sample): commas, quoting and escaping in one place. It writes
// compactly (no spaces), keys in the order given; the caller keeps the nesting
// balanced.
#pragma once

#include <concepts>
#include <string>
#include <string_view>
#include <vector>

namespace knot::cli {

// Shortest round-trip form of a double ("24.375", "50"), as JSON and CSV
// numbers are written.
std::string format_double(double v);

// s as a JSON string, quotes included: " and \ escaped, control characters
// as \b \f \n \r \t or \u00XX; every other byte (UTF-8 included) as it is.
std::string json_quote(std::string_view s);

class JsonWriter {
  public:
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    // The name of the next member of the current object.
    JsonWriter& key(std::string_view name);

    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
    JsonWriter& value(bool b);
    template <std::integral T>
    requires(!std::same_as<T, bool>) JsonWriter& value(T n) { return raw(std::to_string(n)); }
    // The shortest text that reads back as the same double; null when it is
    // not finite (JSON has no nan or inf).
    JsonWriter& value(double d);
    JsonWriter& null() { return raw("null"); }

    // key(name).value(v), the common case.
    template <class T> JsonWriter& member(std::string_view name, const T& v) {
        return key(name).value(v);
    }

    const std::string& text() const { return out_; }

  private:
    JsonWriter& raw(std::string_view token); // a value as it is, after a comma if one is due
    void separate();
    JsonWriter& open(char c);
    JsonWriter& close(char c);

    std::string out_;
    std::vector<bool> has_items_; // per open object or array: a comma is due before the next item
    bool after_key_ = false;
};

} // namespace knot::cli
