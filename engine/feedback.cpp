// Motion blur by feedback. A frame must stay a pure function of its number,
// so a scene does not keep its last output: it renders the few frames
// before it (feedback_depth of them) and runs the feedback recurrence
// out = mix(new, out, w) forward from the oldest. Older frames would
// weigh less than half a level.
#include "engine/feedback.hpp"

#include "engine/light.hpp"

#include <algorithm>

namespace knot {

void blend_feedback(Framebuffer& trail, const Framebuffer& fresh, int rows, std::int32_t w) {
    const auto weight = static_cast<std::uint32_t>(std::clamp(w, 0, kFactorOne));
    const auto n = static_cast<std::size_t>(std::clamp(rows, 0, kScreenH) * kScreenW);
    for (std::size_t i = 0; i < n; ++i)
        trail.color[i] = mix_q8(fresh.color[i], trail.color[i], weight);
}

int feedback_depth(std::int32_t w, int cap) {
    const std::int64_t weight = std::clamp(w, 0, kFactorOne);
    std::int64_t level = 255 * kFactorOne; // Q8
    int k = 0;
    while (k < cap && level >= 128 * kFactorOne) {
        level = level * weight >> kFactorShift;
        ++k;
    }
    return k;
}

} // namespace knot
