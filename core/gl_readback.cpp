// gl_readback.cpp: the current GL framebuffer as an Image (kept apart from image.cpp, which
// must link without GL).
#include <GL/gl.h>

#include <cstring>
#include <vector>

#include "image.h"

namespace gt {

Image read_gl_pixels(int width, int height) { return read_gl_pixels(0, 0, width, height); }

Image read_gl_pixels(int x, int y, int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    std::vector<uint8_t> bottom_up(static_cast<size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    img.rgba.resize(bottom_up.size());
    const size_t row = static_cast<size_t>(width) * 4;
    for (int r = 0; r < height; ++r)
        std::memcpy(&img.rgba[r * row], &bottom_up[(height - 1 - r) * row], row);
    return img;
}

}  // namespace gt
