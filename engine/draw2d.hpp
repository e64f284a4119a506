// 2D drawing for the demo and the HUD: clear, filled rectangles, lines and
// 8x8 text. Everything clips to the framebuffer.
#pragma once

#include "engine/framebuffer.hpp"

#include <string_view>

namespace knot {

// Fills the colour buffer and resets the depth buffer to "infinitely far".
void clear(Framebuffer& fb, Pixel color);

void fill_rect(Framebuffer& fb, int x, int y, int w, int h, Pixel color);

// Both end points included (Bresenham).
void draw_line(Framebuffer& fb, int x0, int y0, int x1, int y1, Pixel color);

// Draws text with its top-left corner at (x, y), each font pixel a
// scale x scale block; '\n' starts a new line. Returns the width in pixels
// of the longest line.
int draw_text(Framebuffer& fb, int x, int y, std::string_view text, Pixel color, int scale = 1);

// The width draw_text would return.
int text_width(std::string_view text, int scale = 1);

} // namespace knot
