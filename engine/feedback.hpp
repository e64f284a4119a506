// Motion blur by feedback: the frame before, blended into the new one.
#pragma once

#include "engine/framebuffer.hpp"

#include <cstdint>

namespace knot {

// One step of the feedback recurrence, in place: trail = fresh * (256 - w) / 256
// + trail * w / 256 per channel (mix_q8), over the first `rows` rows; w is
// clamped to 0..256 (0: no trail, 256: frozen).
void blend_feedback(Framebuffer& trail, const Framebuffer& fresh, int rows, std::int32_t w);

// How many frames back a feedback trail of weight w must start for the
// frames before it to weigh under half a level: w^k * 255 < 128 (Q8), at most `cap`.
int feedback_depth(std::int32_t w, int cap);

} // namespace knot
