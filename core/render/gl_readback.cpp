// gl_readback.cpp: the current GL framebuffer as an Image (kept apart from image.cpp, which
// must link without GL).
#include <GL/gl.h>

#include <cstring>
#include <vector>

#include "core/image/image.h"

namespace gt {

Image read_gl_pixels(int width, int height) { return read_gl_pixels(0, 0, width, height); }

Image read_gl_pixels(int x, int y, int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(static_cast<size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    // GL gives the bottom row first; flip in place (one buffer, not two: large fresh
    // allocations cost page faults).
    const size_t row = static_cast<size_t>(width) * 4;
    std::vector<uint8_t> tmp(row);
    for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
        uint8_t* a = &img.rgba[top * row];
        uint8_t* b = &img.rgba[bottom * row];
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return img;
}

}  // namespace gt
