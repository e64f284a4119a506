// Golden-frame comparison, Flutter-style: exact by default, one switch
// (KNOT_UPDATE_GOLDENS=1) rewrites the goldens, and a mismatch leaves
// <name>_expected.png, <name>_actual.png and <name>_diff.png where a person can look.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace knot::golden {

// An RGB image as the comparison sees it: XRGB pixels, row-major.
struct Image {
    int w = 0;
    int h = 0;
    std::vector<std::uint32_t> px;
};

struct Difference {
    long long pixels = 0; // how many pixels differ
    int max_channel = 0;  // the largest difference of one channel, 0..255
};

// Pixel-by-pixel comparison of two images of the same size.
Difference compare(const Image& expected, const Image& actual);

// Differing pixels in red over a faded grey copy of the expected image.
Image diff_image(const Image& expected, const Image& actual);

// Decodes a PNG file; false (and a reason) when it is missing or corrupt.
bool load_png(const std::string& path, Image& out, std::string& why);

// The result of checking one frame against its golden.
struct Outcome {
    bool ok = false;
    bool updated = false;
    std::string message; // one line: why it failed, or what was updated
};

// A golden of one flat colour (a frame in the middle of a fade) says nothing
// about its scene: the harness refuses a frame with fewer distinct colours
// than this, unless the test states that a flat frame is what it means.
inline constexpr std::size_t kMinGoldenColors = 8;
enum class Content { picture, flat_intended };

// How many distinct colours an image has.
std::size_t distinct_colors(const Image& img);

// Compares `actual` with golden_dir/name.png. With KNOT_UPDATE_GOLDENS=1 it
// writes the golden instead (only when it changed, so a second update writes
// nothing). On failure it writes the three images into failures_dir. A
// picture with fewer than kMinGoldenColors colours fails (and is never
// written) unless content is flat_intended.
Outcome check(const std::string& golden_dir, const std::string& failures_dir,
              const std::string& name, const Image& actual, Content content = Content::picture);

} // namespace knot::golden
