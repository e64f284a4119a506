// The side-by-side stills of effects/stills.hpp: linear left, spline right,
// each a whole frame, labelled in a band above.
#include "effects/stills.hpp"

#include "engine/draw2d.hpp"
#include "engine/fixed_math.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace knot {

namespace {

constexpr EvalMode kSides[2] = {EvalMode::linear, EvalMode::spline};
constexpr int kOldestWeight = kFactorOne / 4; // the oldest ghost of a trail

// A blank still with each side's label centred in the band above it.
Still labelled_still(const std::string (&labels)[2]) {
    Still s{kStillWidth, kStillHeight,
            std::vector<Pixel>(static_cast<std::size_t>(kStillWidth) * kStillHeight, 0)};
    const auto band = std::make_unique<Framebuffer>();
    for (int side = 0; side < 2; ++side) {
        clear(*band, 0);
        const std::string_view text = labels[side];
        draw_text(*band, (kScreenW - text_width(text)) / 2, (kStillLabelRows - 8) / 2, text,
                  side == 0 ? rgb(255, 150, 120) : rgb(150, 255, 170));
        for (int y = 0; y < kStillLabelRows; ++y)
            std::copy_n(band->color.begin() + y * kScreenW, kScreenW,
                        s.pixels.begin() + y * kStillWidth + side * kScreenW);
    }
    return s;
}

// Copies a whole frame under the band, on the given side.
void put_frame(Still& s, int side, const Pixel* frame) {
    for (int y = 0; y < kScreenH; ++y)
        std::copy_n(frame + y * kScreenW, kScreenW,
                    s.pixels.begin() + (kStillLabelRows + y) * kStillWidth + side * kScreenW);
}

int channel(Pixel p, int shift) {
    return static_cast<int>((p >> shift) & 255u);
}

// A channel times a Q8 weight, rounded to nearest.
int scaled(Pixel p, int shift, int weight_q8) {
    return (channel(p, shift) * weight_q8 + QFactor::half) >> kFactorShift;
}

} // namespace

Still compare_still(const Demo& demo, Frame frame, bool falcon) {
    Still s = labelled_still({"linear", "spline"});
    const auto fb = std::make_unique<Framebuffer>();
    for (int side = 0; side < 2; ++side) {
        render_frame(demo, frame, RenderOptions{kSides[side], falcon}, *fb);
        put_frame(s, side, fb->color.data());
    }
    return s;
}

std::vector<Frame> trail_frames(Frame from, Frame to, Frame every) {
    std::vector<Frame> frames;
    if (every < 1 || from > to) return frames;
    for (Frame f = to; f >= from; f -= every) {
        frames.push_back(f);
        if (f - from < every) break;
    }
    std::reverse(frames.begin(), frames.end());
    return frames;
}

int trail_weight_q8(int age, int n) {
    if (n <= 1) return kFactorOne;
    const int span = kFactorOne - kOldestWeight;
    return kFactorOne - (2 * span * age + (n - 1)) / (2 * (n - 1));
}

void trail_blend(Pixel* acc, const Pixel* frame, int count, int weight_q8) {
    for (int i = 0; i < count; ++i) {
        const Pixel a = acc[i], f = frame[i];
        acc[i] = rgb(std::max(channel(a, 16), scaled(f, 16, weight_q8)),
                     std::max(channel(a, 8), scaled(f, 8, weight_q8)),
                     std::max(channel(a, 0), scaled(f, 0, weight_q8)));
    }
}

Still trail_still(const Demo& demo, Frame from, Frame to, Frame every, bool falcon,
                  const std::function<void()>& between) {
    const std::vector<Frame> frames = trail_frames(from, to, every);
    const int n = static_cast<int>(frames.size());
    if (n == 0 || n > kMaxTrailFrames)
        throw std::invalid_argument("trail_still: empty or too long a range");
    const std::string range = std::to_string(from) + ".." + std::to_string(to);
    Still s = labelled_still({"linear " + range, "spline " + range});
    const auto fb = std::make_unique<Framebuffer>();
    for (int side = 0; side < 2; ++side) {
        std::vector<Pixel> acc(kScreenPixels, 0);
        for (int k = 0; k < n; ++k) {
            render_frame(demo, frames[static_cast<std::size_t>(k)],
                         RenderOptions{kSides[side], falcon}, *fb);
            trail_blend(acc.data(), fb->color.data(), kScreenPixels, trail_weight_q8(n - 1 - k, n));
            if (between) between();
        }
        put_frame(s, side, acc.data());
    }
    return s;
}

} // namespace knot
