// YUV4MPEG2 output.
#include "tools/y4m.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <unistd.h>
#include <utility>

namespace knot::cli {

namespace {

std::uint8_t clamp8(int v) {
    return static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v);
}

int red(Pixel p) {
    return static_cast<int>((p >> 16) & 255);
}
int green(Pixel p) {
    return static_cast<int>((p >> 8) & 255);
}
int blue(Pixel p) {
    return static_cast<int>(p & 255);
}

std::uint8_t luma(int r, int g, int b) {
    return clamp8(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
}
std::uint8_t chroma_u(int r, int g, int b) {
    return clamp8(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128);
}
std::uint8_t chroma_v(int r, int g, int b) {
    return clamp8(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128);
}

} // namespace

Yuv rgb_to_yuv601(int r, int g, int b) {
    return {luma(r, g, b), chroma_u(r, g, b), chroma_v(r, g, b)};
}

std::string y4m_header(int w, int h, int fps, Chroma chroma) {
    return "YUV4MPEG2 W" + std::to_string(w) + " H" + std::to_string(h) + " F" +
           std::to_string(fps) + ":1 Ip A1:1 " + (chroma == Chroma::c444 ? "C444" : "C420jpeg") +
           "\n";
}

std::size_t y4m_frame_size(int w, int h, Chroma chroma) {
    const std::size_t luma_bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    if (chroma == Chroma::c444) return 6 + 3 * luma_bytes;
    const std::size_t cw = static_cast<std::size_t>((w + 1) / 2);
    const std::size_t ch = static_cast<std::size_t>((h + 1) / 2);
    return 6 + luma_bytes + 2 * cw * ch;
}

void append_y4m_frame(const Pixel* xrgb, int w, int h, int stride, Chroma chroma,
                      std::vector<std::uint8_t>& out) {
    static const char kFrame[] = "FRAME\n";
    out.insert(out.end(), kFrame, kFrame + 6);
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    const std::size_t y0 = out.size();
    if (chroma == Chroma::c444) {
        out.resize(y0 + 3 * n);
        std::uint8_t* py = out.data() + y0;
        std::uint8_t* pu = py + n;
        std::uint8_t* pv = pu + n;
        for (int y = 0; y < h; ++y) {
            const Pixel* row = xrgb + static_cast<std::ptrdiff_t>(y) * stride;
            for (int x = 0; x < w; ++x) {
                const int r = red(row[x]), g = green(row[x]), b = blue(row[x]);
                *py++ = luma(r, g, b);
                *pu++ = chroma_u(r, g, b);
                *pv++ = chroma_v(r, g, b);
            }
        }
        return;
    }
    const int cw = (w + 1) / 2, ch = (h + 1) / 2;
    const std::size_t cn = static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch);
    out.resize(y0 + n + 2 * cn);
    std::uint8_t* py = out.data() + y0;
    std::uint8_t* pu = py + n;
    std::uint8_t* pv = pu + cn;
    for (int y = 0; y < h; ++y) {
        const Pixel* row = xrgb + static_cast<std::ptrdiff_t>(y) * stride;
        for (int x = 0; x < w; ++x)
            *py++ = luma(red(row[x]), green(row[x]), blue(row[x]));
    }
    // Each chroma sample is the rounded mean of its 2x2 block (edge pixels repeat).
    for (int cy = 0; cy < ch; ++cy) {
        for (int cx = 0; cx < cw; ++cx) {
            int r = 0, g = 0, b = 0;
            for (int dy = 0; dy < 2; ++dy) {
                const int y = cy * 2 + dy < h ? cy * 2 + dy : h - 1;
                for (int dx = 0; dx < 2; ++dx) {
                    const int x = cx * 2 + dx < w ? cx * 2 + dx : w - 1;
                    const Pixel p = xrgb[static_cast<std::ptrdiff_t>(y) * stride + x];
                    r += red(p);
                    g += green(p);
                    b += blue(p);
                }
            }
            r = (r + 2) >> 2;
            g = (g + 2) >> 2;
            b = (b + 2) >> 2;
            *pu++ = chroma_u(r, g, b);
            *pv++ = chroma_v(r, g, b);
        }
    }
}

Y4mWriter::Y4mWriter(const std::string& path, int w, int h, int fps, Chroma chroma,
                     std::function<void()> on_wait)
    : file_(path, std::move(on_wait)) {
    file_.write(y4m_header(w, h, fps, chroma));
}

} // namespace knot::cli
