// text.h: drawing a line of text into an Image (stb_truetype, DejaVu Sans Mono), for the
// labels of contact sheets rendered headless.
#pragma once

#include <string>

#include "core/image/image.h"

namespace gt {

// Draws `text` with its top-left at (x, y), `pixel_height` tall, in the colour rgb. Returns
// false (and draws nothing) when the font file cannot be read.
bool draw_text(Image& img, int x, int y, const std::string& text, float pixel_height,
               const uint8_t rgb[3]);

// The monospaced font used for labels and the command window.
std::string default_font_path();

}  // namespace gt
