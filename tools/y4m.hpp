// YUV4MPEG2 output: the header, integer BT.601 colour conversion and the
// frame layout that ffmpeg, mpv and x264 read directly.
#pragma once

#include "engine/framebuffer.hpp"

#include <cstdint>
#include <cstdio>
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

// A stream to a file, written atomically (a temporary file beside it, renamed
// into place by commit()), or to stdout for the path "-". Without commit()
// the temporary file is removed. Throws std::runtime_error naming the path.
class Y4mWriter {
  public:
    Y4mWriter(const std::string& path, int w, int h, int fps, Chroma chroma);
    ~Y4mWriter();
    Y4mWriter(const Y4mWriter&) = delete;
    Y4mWriter& operator=(const Y4mWriter&) = delete;

    void write(const std::vector<std::uint8_t>& frame_bytes);
    void commit();

  private:
    void fail(const std::string& what);
    std::string path_;
    std::string temp_;
    std::FILE* file_ = nullptr;
    bool to_stdout_ = false;
    bool committed_ = false;
};

} // namespace knot::cli
