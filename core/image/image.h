// image.h: RGBA8 images and PNG files (written with libpng, read with stb_image).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gt {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // top row first

    const uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
    uint8_t* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Reads the current GL framebuffer (GL_RGBA, bottom row first) into a top-first Image.
Image read_gl_pixels(int width, int height);
// The same for a rectangle whose bottom-left corner is (x, y) in GL window coordinates.
Image read_gl_pixels(int x, int y, int width, int height);

// Writes atomically: a temporary file beside `path`, then rename, so a failed write never
// leaves a partial PNG. Throws std::runtime_error with a one-line message naming the path.
void write_png(const std::string& path, const Image& img);
// The PNG file's bytes (libpng, fast compression), also for standard output (`--out -`).
// Throws std::runtime_error.
std::string encode_png(const Image& img);
Image read_png(const std::string& path);  // throws std::runtime_error
Image decode_png(const std::string& bytes);  // a PNG file's bytes; throws std::runtime_error

// Writes `data` to `path` atomically: a temporary file beside it, fsync, rename, fsync of the
// directory; every byte, the fsync and the close checked. A link to a file replaces the file;
// a device, pipe or socket (/dev/stdout, a FIFO) is written in place, checked to the close.
// Throws std::runtime_error naming the path ("PATH: cannot write: No space left on device").
void write_file_atomic(const std::string& path, const std::string& data);

}  // namespace gt
