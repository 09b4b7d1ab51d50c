// grid_obj.h: a big Wavefront OBJ written at test time, fast: an n x n grid of quads in the
// z = 0 plane, each as two triangles (2 n^2 triangles, (n+1)^2 vertices), through one buffer
// and std::to_chars. 1000 x 1000 (2 million triangles, 57 MB) takes a fraction of a second.
#pragma once

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gt::test {

inline void write_grid_obj(const std::string& path, int n) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + path);
    std::string buf;
    buf.reserve(1 << 22);
    auto num = [&](long v) {
        char s[24];
        const auto r = std::to_chars(s, s + sizeof s, v);
        buf.append(s, r.ptr);
    };
    auto flush = [&](bool always) {
        if (always || buf.size() > (1 << 21)) {
            std::fwrite(buf.data(), 1, buf.size(), f);
            buf.clear();
        }
    };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            buf += "v ";
            num(i);
            buf += ' ';
            num(j);
            buf += " 0\n";
            flush(false);
        }
    for (long j = 0; j < n; ++j)
        for (long i = 0; i < n; ++i) {
            const long a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            const long tris[2][3] = {{a, b, c}, {a, c, d}};
            for (const auto& t : tris) {
                buf += 'f';
                for (int k = 0; k < 3; ++k) {
                    buf += ' ';
                    num(t[k]);
                }
                buf += '\n';
            }
            flush(false);
        }
    flush(true);
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace gt::test
