// Golden-frame comparison and the failure images (see golden.hpp).
#include "tests/golden/golden.hpp"

#include "engine/png.hpp"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO_WARNINGS
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string_view>

namespace knot::golden {

namespace {

int channel(std::uint32_t p, int shift) {
    return static_cast<int>((p >> shift) & 255u);
}

bool update_requested() {
    const char* v = std::getenv("KNOT_UPDATE_GOLDENS");
    return v != nullptr && std::string_view(v) == "1";
}

void save(const std::string& path, const Image& img) {
    write_png(path, img.px.data(), img.w, img.h, img.w);
}

} // namespace

Difference compare(const Image& expected, const Image& actual) {
    Difference d;
    const std::size_t n = std::min(expected.px.size(), actual.px.size());
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t a = expected.px[i], b = actual.px[i];
        if (a == b) continue;
        ++d.pixels;
        for (int shift = 0; shift <= 16; shift += 8)
            d.max_channel =
                std::max(d.max_channel, std::abs(channel(a, shift) - channel(b, shift)));
    }
    return d;
}

Image diff_image(const Image& expected, const Image& actual) {
    Image out{expected.w, expected.h, std::vector<std::uint32_t>(expected.px.size())};
    for (std::size_t i = 0; i < out.px.size(); ++i) {
        const std::uint32_t e = expected.px[i];
        if (i < actual.px.size() && actual.px[i] != e) {
            out.px[i] = 0xff0000u;
        } else {
            const int grey = (channel(e, 16) + channel(e, 8) + channel(e, 0)) / 3;
            const auto faded = static_cast<std::uint32_t>(128 + grey / 4);
            out.px[i] = (faded << 16) | (faded << 8) | faded;
        }
    }
    return out;
}

bool load_png(const std::string& path, Image& out, std::string& why) {
    if (!std::filesystem::exists(path)) {
        why = "golden " + path + " is missing (run with KNOT_UPDATE_GOLDENS=1 to create it)";
        return false;
    }
    int w = 0, h = 0, comp = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &comp, 3);
    if (data == nullptr) {
        const char* reason = stbi_failure_reason(); // null for some refusals
        why = "golden " + path + " is not a readable PNG: " + (reason ? reason : "corrupt data");
        return false;
    }
    out.w = w;
    out.h = h;
    out.px.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (std::size_t i = 0; i < out.px.size(); ++i)
        out.px[i] = (std::uint32_t{data[3 * i]} << 16) | (std::uint32_t{data[3 * i + 1]} << 8) |
                    std::uint32_t{data[3 * i + 2]};
    stbi_image_free(data);
    return true;
}

std::size_t distinct_colors(const Image& img) {
    return std::set<std::uint32_t>(img.px.begin(), img.px.end()).size();
}

Outcome check(const std::string& golden_dir, const std::string& failures_dir,
              const std::string& name, const Image& actual, Content content) {
    const std::string path = golden_dir + "/" + name + ".png";
    if (content == Content::picture) {
        const std::size_t colors = distinct_colors(actual);
        if (colors < kMinGoldenColors)
            return {false, false,
                    name + ": the frame has " + std::to_string(colors) + " distinct colour" +
                        (colors == 1 ? "" : "s") + " (at least " +
                        std::to_string(kMinGoldenColors) +
                        " for a golden): pick a frame where the scene is visible, or state "
                        "Content::flat_intended"};
    }
    Image expected;
    std::string why;
    const bool have = load_png(path, expected, why);
    if (update_requested()) {
        if (have && expected.w == actual.w && expected.h == actual.h &&
            compare(expected, actual).pixels == 0)
            return {true, false, name + ": unchanged"};
        save(path, actual);
        return {true, true, name + ": golden written to " + path};
    }
    if (!have) return {false, false, why};
    if (expected.w != actual.w || expected.h != actual.h)
        return {false, false,
                name + ": golden is " + std::to_string(expected.w) + "x" +
                    std::to_string(expected.h) + ", the frame is " + std::to_string(actual.w) +
                    "x" + std::to_string(actual.h)};
    const Difference d = compare(expected, actual);
    if (d.pixels == 0) return {true, false, name + ": identical"};
    std::filesystem::create_directories(failures_dir);
    const std::string base = failures_dir + "/" + name;
    save(base + "_expected.png", expected);
    save(base + "_actual.png", actual);
    save(base + "_diff.png", diff_image(expected, actual));
    return {false, false,
            name + ": " + std::to_string(d.pixels) + " pixels differ, largest channel difference " +
                std::to_string(d.max_channel) + "; see " + base + "_{expected,actual,diff}.png"};
}

} // namespace knot::golden
