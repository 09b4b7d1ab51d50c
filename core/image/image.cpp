// image.cpp: PNG files and other files, written atomically. No GL here (gl_readback.cpp has
// it), so that what only saves files, such as the state loader's fuzzer, links without a GL.
#include "core/image/image.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>

#ifdef __EMSCRIPTEN__
// The web page has no libpng (nor Debian's compiled stb): stb's encoder and decoder, built here.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>
#include <stb_image_write.h>
#else
#include <png.h>
#include <stb_image.h>
#endif

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace gt {

namespace {

std::runtime_error write_error(const std::string& path, int err) {
    return std::runtime_error(path + ": cannot write: " + std::strerror(err));
}

// Every byte to fd, or the errno of the write that failed.
int write_all(int fd, const std::string& data) {
    size_t off = 0;
    while (off < data.size()) {
        const ssize_t n = ::write(fd, data.data() + off, data.size() - off);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return EIO;
        off += static_cast<size_t>(n);
    }
    return 0;
}

// A device, a pipe or a socket (--out /dev/stdout, a FIFO): written in place, since renaming a
// file over it would replace the device's name with a file. Checked to the close.
void write_in_place(const std::string& path, const std::string& data) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) throw write_error(path, errno);
    const int err = write_all(fd, data);
    if (::close(fd) != 0 && err == 0 && errno != EINTR) throw write_error(path, errno);
    if (err) throw write_error(path, err);
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& data) {
    struct stat st {};
    std::string target = path;
    if (::stat(path.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode)) {
            if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": cannot write: is a directory");
            write_in_place(path, data);
            return;
        }
        // A link to a file: the file is replaced and the link stays a link.
        char resolved[PATH_MAX];
        if (::realpath(path.c_str(), resolved)) target = resolved;
    }
    const std::string tmp = target + ".tmp-" + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw write_error(path, errno);
    // fsync before rename: a crash then leaves either the old file or the whole new one.
    int err = write_all(fd, data);
    if (!err && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && !err && errno != EINTR) err = errno;
    if (!err && ::rename(tmp.c_str(), target.c_str()) != 0) err = errno;
    if (err) {
        ::unlink(tmp.c_str());
        throw write_error(path, err);
    }
    // The rename itself is on disk only once the directory is: a crash right after a save
    // must not bring the old file back.
    const std::string dir = target.find('/') == std::string::npos ? "." : target.substr(0, target.rfind('/') + 1);
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);  // some file systems refuse a directory's fsync (EINVAL): nothing to do then
        ::close(dfd);
    }
}

#ifdef __EMSCRIPTEN__
std::string encode_png(const Image& img) {
    std::string bytes;
    const int ok = stbi_write_png_to_func(
        [](void* out, void* data, int size) { static_cast<std::string*>(out)->append(static_cast<const char*>(data), static_cast<size_t>(size)); },
        &bytes, img.width, img.height, 4, img.rgba.data(), img.width * 4);
    if (!ok) throw std::runtime_error("cannot encode PNG");
    return bytes;
}
#else
std::string encode_png(const Image& img) {
    // libpng at zlib's fastest level with the Up filter: a rendered view (large flat
    // background, smooth shading) compresses almost as well as at the default level, in a
    // fraction of the time (see the render benchmark).
    std::string bytes;
    bytes.reserve(static_cast<size_t>(img.width) * img.height);  // rarely exceeded: one allocation
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) throw std::runtime_error("cannot encode PNG: out of memory");
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        throw std::runtime_error("cannot encode PNG");
    }
    png_set_write_fn(
        png, &bytes,
        [](png_structp p, png_bytep data, png_size_t size) {
            static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), size);
        },
        nullptr);
    png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_write_info(png, info);
    const size_t row = static_cast<size_t>(img.width) * 4;
    for (int y = 0; y < img.height; ++y)
        png_write_row(png, const_cast<png_bytep>(img.rgba.data() + static_cast<size_t>(y) * row));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return bytes;
}

#endif

void write_png(const std::string& path, const Image& img) {
    std::string bytes;
    try {
        bytes = encode_png(img);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    write_file_atomic(path, bytes);
}

Image decode_png(const std::string& bytes) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                                static_cast<int>(bytes.size()), &w, &h, &n, 4);
    if (!data) throw std::runtime_error(std::string("cannot read PNG: ") + stbi_failure_reason());
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
    stbi_image_free(data);
    return img;
}

Image read_png(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot read PNG: cannot open the file");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
        return decode_png(bytes);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

}  // namespace gt
