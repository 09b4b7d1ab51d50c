// text.cpp: stb_truetype rasterizes each glyph; we blend it into the image.
#include "core/image/text.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#ifndef GLTUTOR_FONT
#define GLTUTOR_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"
#endif

namespace gt {

std::string default_font_path() { return GLTUTOR_FONT; }

bool draw_text(Image& img, int x, int y, const std::string& text, float pixel_height,
               const uint8_t rgb[3]) {
    std::ifstream in(default_font_path(), std::ios::binary);
    if (!in) return false;
    const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    stbtt_fontinfo font;
    if (!stbtt_InitFont(&font, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0))) return false;
    const float scale = stbtt_ScaleForPixelHeight(&font, pixel_height);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&font, &ascent, &descent, &gap);
    const int baseline = y + static_cast<int>(std::lround(ascent * scale));
    float pen = static_cast<float>(x);
    for (unsigned char ch : text) {
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&font, ch, &advance, &lsb);
        int w = 0, h = 0, xo = 0, yo = 0;
        unsigned char* bmp = stbtt_GetCodepointBitmap(&font, 0, scale, ch, &w, &h, &xo, &yo);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const int px = static_cast<int>(pen) + xo + i, py = baseline + yo + j;
                if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
                const float a = bmp[j * w + i] / 255.0f;
                uint8_t* d = img.at(px, py);
                for (int c = 0; c < 3; ++c)
                    d[c] = static_cast<uint8_t>(std::lround(d[c] * (1 - a) + rgb[c] * a));
            }
        stbtt_FreeBitmap(bmp, nullptr);
        pen += advance * scale;
    }
    return true;
}

}  // namespace gt
