// YUV4MPEG2 output: the header, integer BT.601 colour conversion and the
// frame layout that ffmpeg, mpv and x264 read directly.
#pragma once

#include "engine/atomic_file.hpp"
#include "engine/framebuffer.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace knot::cli {

// C444: one Y, U and V sample per pixel. C420jpeg: U and V are the average of
// each 2x2 block (centred siting, as JPEG does).
enum class Chroma { c444, c420jpeg };

struct Yuv {
    std::uint8_t y = 0, u = 0, v = 0;
    friend bool operator==(const Yuv&, const Yuv&) = default;
};

// Studio-swing BT.601 in integers (Y 16..235, U and V 16..240):
// Y = ((66R + 129G + 25B + 128) >> 8) + 16, U and V likewise.
Yuv rgb_to_yuv601(int r, int g, int b);

// "YUV4MPEG2 W320 H200 F50:1 Ip A1:1 C444\n"
std::string y4m_header(int w, int h, int fps, Chroma chroma);

// Bytes of one frame including its "FRAME\n" line.
std::size_t y4m_frame_size(int w, int h, Chroma chroma);

// Appends "FRAME\n" and the Y, U, V planes of w x h XRGB pixels (row stride in pixels).
void append_y4m_frame(const Pixel* xrgb, int w, int h, int stride, Chroma chroma,
                      std::vector<std::uint8_t>& out);

// A video stream to a file or to stdout ("-"), through OutputFile
// (engine/atomic_file.hpp): a file appears at commit(), whole, or not at all.
// The header is written at once, so a path that cannot be written fails
// before the first frame. Throws std::runtime_error naming the path.
// on_wait: see OutputFile::on_wait; it lets a signal stop the wait for a
// FIFO's reader and a write to a reader that stopped reading.
class Y4mWriter {
  public:
    Y4mWriter(const std::string& path, int w, int h, int fps, Chroma chroma,
              std::function<void()> on_wait = {});

    void write(const std::vector<std::uint8_t>& frame_bytes) {
        file_.write(frame_bytes.data(), frame_bytes.size());
    }
    void commit() { file_.commit(); }

  private:
    OutputFile file_;
};

} // namespace knot::cli
