// .rocket XML: written as text directly (the format is four elements deep);
// read with expat's streaming callbacks, which see each element with its
// position, so every error names the line and column of the element at fault.
#include "tools/rocket_xml.hpp"
#include "splines/shown_path.hpp"

#include <expat.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

namespace knot::cli {

namespace {

void escape_attr(std::string_view s, std::string& out) {
    for (const char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\n':
            out += "&#10;";
            break;
        case '\r':
            out += "&#13;";
            break;
        case '\t':
            out += "&#9;";
            break;
        default:
            out += c;
        }
    }
}

struct Reader {
    XML_Parser parser = nullptr;
    std::string file; // as messages show it
    RocketProject* out = nullptr;
    std::string error;
    // <sync>: the Qt editor. <rootElement>: RocketEditor since 2014 (its
    // bookmarks, loopmarks and folded groups beside <tracks>). <tracks>: older
    // RocketEditor files.
    enum class Root { none, sync, editor, tracks } root = Root::none;
    int depth = 0;
    bool in_tracks = false;
    bool in_track = false;
    int tracks_depth = 0;
    // The tracks so far and their lines, for duplicates.
    std::unordered_map<std::string, long> names;

    void fail(std::string what, std::string expected) {
        if (!error.empty()) return;
        error = file + ":" + std::to_string(XML_GetCurrentLineNumber(parser)) + ":" +
                std::to_string(XML_GetCurrentColumnNumber(parser) + 1) + ": error: " + what +
                " (expected " + expected + ")";
        XML_StopParser(parser, XML_FALSE);
    }

    static const char* attr(const XML_Char** atts, const char* name) {
        for (int i = 0; atts[i] != nullptr; i += 2)
            if (std::strcmp(atts[i], name) == 0) return atts[i + 1];
        return nullptr;
    }

    bool integer(const char* text, std::int64_t lo, std::int64_t hi, std::int64_t& v) {
        const char* end = text + std::strlen(text);
        const auto r = std::from_chars(text, end, v);
        return r.ec == std::errc{} && r.ptr == end && end != text && v >= lo && v <= hi;
    }

    bool required_int(const XML_Char** atts, const char* element, const char* name, std::int64_t lo,
                      std::int64_t hi, std::int64_t& v) {
        const char* text = attr(atts, name);
        if (text == nullptr) {
            fail(std::string("<") + element + "> without " + name + "=",
                 std::string(name) + "=\"" + std::to_string(lo) + " .. " + std::to_string(hi) +
                     "\"");
            return false;
        }
        if (!integer(text, lo, hi, v)) {
            fail(std::string("<") + element + "> " + name + "=\"" + clip(text) +
                     "\" is not a whole number in range",
                 std::to_string(lo) + " .. " + std::to_string(hi));
            return false;
        }
        return true;
    }

    bool optional_int(const XML_Char** atts, const char* element, const char* name, std::int64_t lo,
                      std::int64_t hi, std::optional<std::int64_t>& v) {
        if (attr(atts, name) == nullptr) return true;
        std::int64_t x = 0;
        if (!required_int(atts, element, name, lo, hi, x)) return false;
        v = x;
        return true;
    }

    static std::string clip(std::string_view s) {
        std::string o;
        for (char c : s.substr(0, 40))
            o += (static_cast<unsigned char>(c) >= 32 && c != 127) ? c : '?';
        return s.size() > 40 ? o + "..." : o;
    }

    void start(const char* name, const XML_Char** atts) {
        ++depth;
        if (depth == 1) {
            if (std::strcmp(name, "sync") == 0) {
                root = Root::sync;
            } else if (std::strcmp(name, "rootElement") == 0) {
                root = Root::editor;
            } else if (std::strcmp(name, "tracks") == 0) {
                root = Root::tracks;
                open_tracks(atts);
            } else {
                fail("root element <" + clip(name) + ">",
                     "<sync> (Rocket's Qt editor) or <rootElement> (RocketEditor)");
                return;
            }
            if (root == Root::sync) {
                std::optional<std::int64_t> rows;
                if (!optional_int(atts, "sync", "rows", 0, std::numeric_limits<std::int32_t>::max(),
                                  rows))
                    return;
                out->rows = rows.value_or(0);
            }
            return;
        }
        if ((root == Root::sync || root == Root::editor) && depth == 2 &&
            std::strcmp(name, "tracks") == 0) {
            open_tracks(atts);
            return;
        }
        if (in_tracks && depth == tracks_depth + 1 && std::strcmp(name, "track") == 0) {
            const char* track_name = attr(atts, "name");
            if (track_name == nullptr || *track_name == '\0') {
                fail("<track> without a name", "<track name=\"NAME\">");
                return;
            }
            const long line = static_cast<long>(XML_GetCurrentLineNumber(parser));
            if (const auto [at, fresh] = names.emplace(track_name, line); !fresh) {
                fail(std::string("duplicate track '") + clip(track_name) + "', first on line " +
                         std::to_string(at->second),
                     "each track once");
                return;
            }
            out->tracks.push_back(
                {track_name, {}, file + ":" + std::to_string(XML_GetCurrentLineNumber(parser))});
            in_track = true;
            return;
        }
        if (in_track && depth == tracks_depth + 2 && std::strcmp(name, "key") == 0) key(atts);
        // Anything else (bookmarks, colours, folded groups) is not knot's business.
    }

    void open_tracks(const XML_Char** atts) {
        in_tracks = true;
        tracks_depth = depth;
        std::optional<std::int64_t> rows, rpb, bpm;
        const std::int64_t big = std::numeric_limits<std::int32_t>::max();
        if (!optional_int(atts, "tracks", "rows", 0, big, rows) ||
            !optional_int(atts, "tracks", "rowsPerBeat", 1, 256, rpb) ||
            !optional_int(atts, "tracks", "beatsPerMin", 1, 1000, bpm))
            return;
        if (rows) out->rows = *rows;
        if (rpb) out->rows_per_beat = static_cast<int>(*rpb);
        if (bpm) out->bpm = static_cast<int>(*bpm);
    }

    void key(const XML_Char** atts) {
        RocketTrack& t = out->tracks.back();
        std::int64_t row = 0, type = 0;
        if (!required_int(atts, "key", "row", 0, std::numeric_limits<std::int32_t>::max(), row) ||
            !required_int(atts, "key", "interpolation", 0, kRocketTypeCount - 1, type))
            return;
        const char* text = attr(atts, "value");
        if (text == nullptr) {
            fail("<key> without value=", "value=\"a number\"");
            return;
        }
        float v = 0;
        const char* end = text + std::strlen(text);
        const char* begin = text + (*text == '+' ? 1 : 0);
        auto r = std::from_chars(begin, end, v);
        if (r.ec == std::errc::result_out_of_range && r.ptr == end) {
            // Too small for a float is 0, as the editor's float would be;
            // too large is no value at all.
            if (!(std::fabs(std::strtod(begin, nullptr)) < 1.0)) {
                fail("<key> value=\"" + clip(text) + "\" is outside a float's range",
                     "a Rocket value: a 32-bit float");
                return;
            }
            v = 0;
            r.ec = std::errc{};
        }
        if (r.ec != std::errc{} || r.ptr != end || begin == end) {
            fail("<key> value=\"" + clip(text) + "\" is not a number",
                 "a decimal number like -1.25");
            return;
        }
        if (!std::isfinite(v)) {
            fail("<key> value=\"" + clip(text) + "\" is not a finite number",
                 "a decimal number like -1.25");
            return;
        }
        if (static_cast<int>(t.keys.size()) >= kMaxRocketXmlKeys) {
            fail("track '" + clip(t.name) + "' has too many keys",
                 "at most " + std::to_string(kMaxRocketXmlKeys));
            return;
        }
        const auto it =
            std::lower_bound(t.keys.begin(), t.keys.end(), row,
                             [](const RocketKey& k, std::int64_t x) { return k.row < x; });
        if (it != t.keys.end() && it->row == row) {
            fail("track '" + clip(t.name) + "' has two keys on row " + std::to_string(row),
                 "one key a row");
            return;
        }
        t.keys.insert(it, {row, v, static_cast<std::uint8_t>(type)});
    }

    void end() {
        if (in_track && depth == tracks_depth + 1) in_track = false;
        if (in_tracks && depth == tracks_depth) in_tracks = false;
        --depth;
    }
};

} // namespace

std::string rocket_float_text(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string write_rocket_xml(const std::vector<RocketTrack>& tracks, std::int64_t rows) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<sync rows=\"";
    out += std::to_string(rows);
    out += "\">\n <tracks>\n";
    for (const RocketTrack& t : tracks) {
        out += "  <track name=\"";
        escape_attr(t.name, out);
        out += "\">\n";
        for (const RocketKey& k : t.keys) {
            out += "   <key row=\"";
            out += std::to_string(k.row);
            out += "\" value=\"";
            out += rocket_float_text(k.value);
            out += "\" interpolation=\"";
            out += std::to_string(k.type);
            out += "\"/>\n";
        }
        out += "  </track>\n";
    }
    out += " </tracks>\n</sync>\n";
    return out;
}

bool read_rocket_xml(std::string_view text, const std::string& file, RocketProject& out,
                     std::string& error) {
    out = RocketProject{};
    Reader r;
    r.file = shown_path(file);
    r.out = &out;
    r.parser = XML_ParserCreate(nullptr);
    if (r.parser == nullptr) {
        error = r.file + ": error: out of memory for the XML parser";
        return false;
    }
    XML_SetUserData(r.parser, &r);
    XML_SetElementHandler(
        r.parser,
        [](void* u, const XML_Char* name, const XML_Char** atts) {
            static_cast<Reader*>(u)->start(name, atts);
        },
        [](void* u, const XML_Char*) { static_cast<Reader*>(u)->end(); });
    const bool parsed =
        text.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()) &&
        XML_Parse(r.parser, text.data(), static_cast<int>(text.size()), XML_TRUE) == XML_STATUS_OK;
    if (!parsed && r.error.empty()) {
        r.error = r.file + ":" + std::to_string(XML_GetCurrentLineNumber(r.parser)) + ":" +
                  std::to_string(XML_GetCurrentColumnNumber(r.parser) + 1) +
                  ": error: malformed XML: " + XML_ErrorString(XML_GetErrorCode(r.parser)) +
                  " (expected a Rocket project file)";
    }
    if (r.error.empty() && !r.in_tracks && r.tracks_depth == 0)
        r.error = r.file +
                  ":1:1: error: no <tracks> element (expected <sync><tracks>...</tracks></sync>)";
    XML_ParserFree(r.parser);
    if (!r.error.empty()) {
        error = r.error;
        out = RocketProject{};
        return false;
    }
    return true;
}

} // namespace knot::cli
