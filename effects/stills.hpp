// Stills that put the linear and the spline path side by side, at full size:
// one frame of each (`knot render --compare`), and an onion-skin trail of a
// range of frames (`knot render --trail`), where the jerk of linear motion at
// a key shows as a sudden change in the spacing of the ghosts.
#pragma once

#include "effects/demo.hpp"
#include "engine/framebuffer.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace knot {

// A picture of any size, row by row.
struct Still {
    int width = 0;
    int height = 0;
    std::vector<Pixel> pixels;

    Pixel at(int x, int y) const { return pixels[static_cast<std::size_t>(y * width + x)]; }
};

// Rows above the pictures for their labels (8x8 text, 2 rows of margin each side).
inline constexpr int kStillLabelRows = 12;
// Two full frames side by side under their labels: linear left, spline right.
inline constexpr int kStillWidth = 2 * kScreenW;
inline constexpr int kStillHeight = kStillLabelRows + kScreenH;

// Frame `frame` in linear mode (left, x 0..319) and spline mode (right, x
// 320..639), rows kStillLabelRows.. exactly as render_frame draws them, with
// "linear" and "spline" above them on black.
Still compare_still(const Demo& demo, Frame frame, bool falcon);

// The frames of a trail: `to`, to - every, to - 2 every, ... down to no
// earlier than `from` (the newest is always `to`), oldest first.
std::vector<Frame> trail_frames(Frame from, Frame to, Frame every);
// More ghosts than this are a mush, and each costs two renders.
inline constexpr int kMaxTrailFrames = 64;

// The weight of the ghost `age` frames back (0 = newest) in a trail of n,
// in Q8: 256 for the newest, falling in equal steps to 64 (a quarter) for the
// oldest, rounded to nearest.
int trail_weight_q8(int age, int n);
// acc = max(acc, frame * weight / 256) per channel (rounded to nearest): a
// ghost shows where it is brighter than what is already there, as on a
// phosphor screen, so a dark background stays dark and nothing saturates.
void trail_blend(Pixel* acc, const Pixel* frame, int count, int weight_q8);

// The trail of trail_frames(from, to, every) in linear mode (left) and spline
// mode (right), laid out as compare_still; `between` is called after each
// frame pair (to check for an interrupt). The range must not be empty nor
// longer than kMaxTrailFrames.
Still trail_still(const Demo& demo, Frame from, Frame to, Frame every, bool falcon,
                  const std::function<void()>& between = {});

} // namespace knot
