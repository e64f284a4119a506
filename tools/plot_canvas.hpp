// A small integer drawing surface of any size for `knot plot`: pixels,
// clipped rectangles, Bresenham lines and text (stb_easy_font's segments).
#pragma once

#include "engine/framebuffer.hpp"

#include <string>
#include <vector>

namespace knot::cli {

class Canvas {
  public:
    Canvas(int w, int h, Pixel background);

    int width() const { return w_; }
    int height() const { return h_; }
    const Pixel* pixels() const { return px_.data(); }
    Pixel at(int x, int y) const {
        return px_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) +
                   static_cast<std::size_t>(x)];
    }

    // Everything clips to the canvas.
    void set(int x, int y, Pixel c);
    void fill_rect(int x, int y, int w, int h, Pixel c);
    void rect_outline(int x, int y, int w, int h, Pixel c);
    void line(int x0, int y0, int x1, int y1, Pixel c);
    // Top-left at (x, y); each font pixel becomes scale x scale pixels.
    void text(int x, int y, const std::string& s, Pixel c, int scale = 1);

  private:
    int w_;
    int h_;
    std::vector<Pixel> px_;
};

// Width and height in pixels of text drawn at scale 1.
int text_width(const std::string& s);
int text_height(const std::string& s);

} // namespace knot::cli
