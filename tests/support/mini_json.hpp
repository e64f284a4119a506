// A small JSON reader for the tests (reference vectors, `knot ... --json`
// output). Strict enough to reject malformed output, no more.
#pragma once

#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace knot::test {

struct Json {
    enum class Type { null, boolean, number, string, array, object } type = Type::null;
    bool b = false;
    double num = 0;
    std::string str;
    std::vector<Json> arr;
    std::map<std::string, Json> obj;

    const Json& operator[](std::size_t i) const { return arr.at(i); }
    const Json& operator[](const std::string& k) const {
        auto it = obj.find(k);
        if (it == obj.end()) throw std::runtime_error("json: no key " + k);
        return it->second;
    }
    bool has(const std::string& k) const { return obj.count(k) != 0; }
    std::size_t size() const { return type == Type::array ? arr.size() : obj.size(); }
    long long as_int() const { return static_cast<long long>(num); }
};

class JsonParser {
  public:
    explicit JsonParser(std::string_view s) : s_(s) {}
    Json parse() {
        Json v = value();
        ws();
        if (i_ != s_.size()) fail("trailing characters");
        return v;
    }

  private:
    std::string_view s_;
    std::size_t i_ = 0;

    [[noreturn]] void fail(const std::string& what) {
        throw std::runtime_error("json: " + what + " at offset " + std::to_string(i_));
    }
    void ws() {
        while (i_ < s_.size() &&
               (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r'))
            ++i_;
    }
    bool eat(char c) {
        ws();
        if (i_ < s_.size() && s_[i_] == c) {
            ++i_;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!eat(c)) fail(std::string("expected '") + c + "'");
    }
    std::string string_lit() {
        expect('"');
        std::string out;
        while (i_ < s_.size() && s_[i_] != '"') {
            if (s_[i_] == '\\') {
                ++i_;
                if (i_ >= s_.size()) fail("bad escape");
                const char e = s_[i_];
                if (e == 'n')
                    out += '\n';
                else if (e == 't')
                    out += '\t';
                else if (e == 'u') {
                    if (i_ + 4 >= s_.size()) fail("bad escape");
                    out += static_cast<char>(
                        std::strtol(std::string(s_.substr(i_ + 1, 4)).c_str(), nullptr, 16));
                    i_ += 4;
                } else
                    out += e;
                ++i_;
            } else {
                out += s_[i_++];
            }
        }
        if (i_ >= s_.size()) fail("unterminated string");
        ++i_;
        return out;
    }
    Json value() {
        ws();
        if (i_ >= s_.size()) fail("unexpected end");
        Json v;
        const char c = s_[i_];
        if (c == '{') {
            ++i_;
            v.type = Json::Type::object;
            if (eat('}')) return v;
            do {
                std::string k = string_lit();
                expect(':');
                v.obj[k] = value();
            } while (eat(','));
            expect('}');
        } else if (c == '[') {
            ++i_;
            v.type = Json::Type::array;
            if (eat(']')) return v;
            do
                v.arr.push_back(value());
            while (eat(','));
            expect(']');
        } else if (c == '"') {
            v.type = Json::Type::string;
            v.str = string_lit();
        } else if (s_.substr(i_, 4) == "null") {
            i_ += 4;
        } else if (s_.substr(i_, 4) == "true") {
            i_ += 4;
            v.type = Json::Type::boolean;
            v.b = true;
        } else if (s_.substr(i_, 5) == "false") {
            i_ += 5;
            v.type = Json::Type::boolean;
        } else {
            const std::string rest(s_.substr(i_, 64));
            char* end = nullptr;
            v.num = std::strtod(rest.c_str(), &end);
            if (end == rest.c_str()) fail("bad value");
            i_ += static_cast<std::size_t>(end - rest.c_str());
            v.type = Json::Type::number;
        }
        return v;
    }
};

inline Json parse_json(std::string_view s) {
    return JsonParser(s).parse();
}

} // namespace knot::test
