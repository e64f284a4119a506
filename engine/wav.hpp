// WAV output: 16-bit stereo PCM in a RIFF file, built in memory (write it
// with write_file_atomic).
#pragma once

#include <cstdint>
#include <vector>

namespace knot {

// Interleaved left/right samples at `rate` Hz as the bytes of a WAV file.
std::vector<std::uint8_t> encode_wav(const std::vector<std::int16_t>& interleaved, int rate);

} // namespace knot
