#ifndef CDSP_RENDER_BITMAP_FONT_H_
#define CDSP_RENDER_BITMAP_FONT_H_

#include <array>
#include <cstdint>
#include <string>

#include "cdsp/render/image.h"

namespace cdsp {

/// Labels on images without a font library: a built-in 5 × 7 pixel font
/// (printable ASCII and the few symbols cdsp's labels use: κ λ σ × ° − → ≤
/// ≥ ∞) with descenders, each glyph in a 6 × 10 cell, drawn `scale` times
/// enlarged.
/// UTF-8 text; a character the font lacks is drawn as '?'.
struct TextStyle {
  int scale = 2;
  std::array<std::uint8_t, 3> color = {40, 40, 40};
};

/// Width and height in pixels of `text` drawn in `style` (one line).
int TextWidth(const std::string& text, const TextStyle& style = {});
int TextHeight(const TextStyle& style = {});

/// Draws `text` with its top-left corner at (x, y); pixels outside the
/// image are skipped.
void DrawText(RgbImage& image, int x, int y, const std::string& text,
              const TextStyle& style = {});

}  // namespace cdsp

#endif  // CDSP_RENDER_BITMAP_FONT_H_
