// Whole-frame passes of the Falcon look.
#include "engine/falcon.hpp"

#include <algorithm>

namespace knot {

void apply_falcon_look(Framebuffer& fb) {
    for (Pixel& p : fb.color)
        p = falcon_quantize(p);
}

void line_double(Framebuffer& fb) {
    // Bottom-up, so no source row is overwritten before it is copied.
    for (int r = kHalfHeight - 1; r >= 0; --r) {
        const auto src = fb.color.begin() + r * kScreenW;
        std::copy(src, src + kScreenW, fb.color.begin() + (2 * r + 1) * kScreenW);
        if (r != 0) std::copy(src, src + kScreenW, fb.color.begin() + 2 * r * kScreenW);
    }
}

} // namespace knot
