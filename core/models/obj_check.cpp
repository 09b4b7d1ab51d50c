// obj_check.cpp: the strict pre-scan of OBJ and MTL text (core/models/obj_check.h).
#include "core/models/obj_check.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "core/models/mesh.h"

namespace gt::obj_check {

namespace fs = std::filesystem;

// Text for a one-line message: control bytes become '?', long strings are cut.
std::string printable(std::string_view s, size_t max) {
    std::string out;
    for (char c : s.substr(0, max))
        out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    if (s.size() > max) out += "...";
    return out;
}

std::string where(const std::string& file, size_t line) {
    return line ? file + ":" + std::to_string(line) : file;
}

[[noreturn]] void fail(const std::string& file, size_t line, const std::string& what) {
    throw ModelError(where(file, line) + ": " + what);
}

// Reads a whole regular file; the outcome is the text or a problem (no line).
std::optional<std::string> read_text(const std::string& path, uintmax_t limit,
                                     std::string& problem, const ProgressSpan& span) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
        problem = "cannot open: no such file";
        return std::nullopt;
    }
    if (fs::is_directory(st)) {
        problem = "is a directory, not a file";
        return std::nullopt;
    }
    // FIFOs and devices could block or never end.
    if (!fs::is_regular_file(st)) {
        problem = "not a regular file";
        return std::nullopt;
    }
    const uintmax_t size = fs::file_size(path, ec);
    if (ec) {
        problem = "cannot read: " + ec.message();
        return std::nullopt;
    }
    if (size > limit) {
        problem = "file too large (" + std::to_string(size >> 20) + " MiB; the limit is " +
                  std::to_string(limit >> 20) + " MiB)";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        problem = std::string("cannot open: ") + std::strerror(errno);
        return std::nullopt;
    }
    std::string text(static_cast<size_t>(size), '\0');
    constexpr size_t kChunk = 8 << 20;  // a cancel is seen within one chunk's read
    for (size_t done = 0; done < text.size();) {
        span.step(double(done) / double(text.size()));
        const size_t n = std::min(kChunk, text.size() - done);
        in.read(text.data() + done, static_cast<std::streamsize>(n));
        if (static_cast<size_t>(in.gcount()) != n) {
            problem = "cannot read the whole file";
            return std::nullopt;
        }
        done += n;
    }
    // A UTF-8 byte order mark would hide the first keyword from both parsers.
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    return text;
}

// Byte-level check: no NUL or other control bytes (tab and line ends aside), no line longer
// than kMaxLineBytes. Lines end at \n, \r\n or a lone \r, as tinyobjloader counts them.
std::optional<Problem> check_bytes(std::string_view text) {
    size_t line = 1, line_start = 0;
    const size_t n = text.size();
    for (size_t i = 0; i < n; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c != 0x7f) {
            if (i - line_start >= kMaxLineBytes)
                return Problem{line, "line longer than 1 MiB (binary data or a broken file)"};
            continue;
        }
        if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < n && text[i + 1] == '\n') ++i;
            ++line;
            line_start = i + 1;
        } else if (c == '\t') {
            continue;
        } else if (c == 0) {
            return Problem{line, "NUL byte: binary data, not a text file"};
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", c);
            return Problem{line,
                           std::string("control byte ") + hex + ": binary data, not a text file"};
        }
    }
    return std::nullopt;
}

// "vertices", "normals", "texture coordinates": the kinds' names in the plural.
std::string plural(const std::string& kind) {
    return kind == "vertex" ? "vertices" : kind + "s";
}

NumberResult parse_real(std::string_view tok, double& out) {
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (b != e && *b == '+') ++b;  // from_chars takes no '+', tinyobjloader does
    if (b == e || *b == '+') return NumberResult::NotANumber;
    // Both read "nan" and "inf" as numbers; the finiteness test below rejects them.
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 170000
    // The web build's libc++ has no from_chars for floating point. strtod reads the same
    // numbers (it also takes hexadecimal ones, which from_chars' general format does not), and
    // gives HUGE_VAL or about zero on overflow and underflow as the branch below does.
    const std::string token(b, e);
    if (token.find_first_of("xX") != std::string::npos) return NumberResult::NotANumber;
    char* end = nullptr;
    out = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) return NumberResult::NotANumber;
#else
    auto [p, ec] = std::from_chars(b, e, out, std::chars_format::general);
    if (p != e) return NumberResult::NotANumber;
    if (ec == std::errc::result_out_of_range) {
        // Overflow or underflow: strtod tells which (HUGE_VAL or about zero).
        out = std::strtod(std::string(b, e).c_str(), nullptr);
    } else if (ec != std::errc()) {
        return NumberResult::NotANumber;
    }
#endif
    if (!std::isfinite(out) || std::fabs(out) > double(FLT_MAX)) return NumberResult::NotFinite;
    return NumberResult::Ok;
}

bool parse_index(std::string_view tok, long long& out) {
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (b != e && *b == '+') ++b;
    if (b == e || *b == '+') return false;
    auto [p, ec] = std::from_chars(b, e, out);
    if (ec == std::errc::result_out_of_range) {
        out = *b == '-' ? -(1LL << 40) : (1LL << 40);  // surely out of range; said so below
        return p == e;
    }
    return ec == std::errc() && p == e;
}

constexpr const char* kKindName[3] = {"vertex", "texture coordinate", "normal"};

ObjScan scan_obj(const std::string& file, std::string_view text, const ProgressSpan& span) {
    ObjScan s;
    std::vector<uint32_t> face_group;
    std::vector<std::string> group_names{""};
    std::unordered_map<std::string, uint32_t> group_ids{{"", 0}};
    std::vector<int32_t> group_material{-1};  // GLM rule: last usemtl while the group was current
    std::unordered_map<std::string, int32_t> material_ids;
    uint32_t group = 0;
    int32_t usemtl = -1;

    auto material_id = [&](std::string_view name, size_t line) {
        auto [it, fresh] =
            material_ids.try_emplace(std::string(name), int32_t(s.material_names.size()));
        if (fresh) {
            s.material_names.emplace_back(name);
            s.material_first_line.push_back(line);
        }
        return it->second;
    };

    for_each_line(text, [&](size_t line, std::string_view l) {
        if ((line & 0xffff) == 0) span.step(double(l.data() - text.data()) / double(std::max<size_t>(1, text.size())));
        Tokens t{l};
        std::string_view kw;
        if (!t.next(kw) || kw[0] == '#') return;

        auto read_reals = [&](const char* what, size_t min, size_t max) {
            std::string_view tok;
            size_t n = 0;
            while (t.next(tok)) {
                if (tok[0] == '#') break;  // a trailing comment
                double d;
                const NumberResult r = parse_real(tok, d);
                if (r == NumberResult::NotANumber)
                    fail(file, line,
                         std::string(what) + ": '" + printable(tok) + "' is not a number");
                if (r == NumberResult::NotFinite)
                    fail(file, line, std::string(what) + " coordinate '" + printable(tok) +
                                         "' is not a finite number");
                if (++n > max)
                    fail(file, line, std::string(what) + " has more than " + std::to_string(max) +
                                         " numbers");
            }
            if (n < min)
                fail(file, line, std::string(what) + " needs " + std::to_string(min) +
                                     " numbers, found " + std::to_string(n));
        };

        if (kw == "v") {
            read_reals("vertex", 3, 7);  // x y z [w] or x y z r g b (a common extension)
            ++s.counts[0];
        } else if (kw == "vt") {
            read_reals("texture coordinate", 1, 3);
            ++s.counts[1];
        } else if (kw == "vn") {
            read_reals("normal", 3, 3);
            ++s.counts[2];
        } else if (kw == "f") {
            std::string_view tok;
            uint32_t corners = 0;
            while (t.next(tok)) {
                if (tok[0] == '#') break;
                // v, v/vt, v//vn or v/vt/vn
                std::string_view part[3];
                bool present[3] = {true, false, false};
                const size_t s1 = tok.find('/');
                if (s1 == std::string_view::npos) {
                    part[0] = tok;
                } else {
                    part[0] = tok.substr(0, s1);
                    const size_t s2 = tok.find('/', s1 + 1);
                    if (s2 == std::string_view::npos) {
                        part[1] = tok.substr(s1 + 1);
                        present[1] = true;
                    } else {
                        part[1] = tok.substr(s1 + 1, s2 - s1 - 1);
                        present[1] = !part[1].empty();
                        part[2] = tok.substr(s2 + 1);
                        present[2] = true;
                        if (part[2].find('/') != std::string_view::npos)
                            part[2] = {}; // rejected below
                    }
                }
                for (int k = 0; k < 3; ++k) {
                    if (!present[k]) continue;
                    long long idx;
                    if (part[k].empty() || !parse_index(part[k], idx))
                        fail(file, line, "malformed face vertex '" + printable(tok) +
                                             "' (expected v, v/vt, v//vn or v/vt/vn)");
                    if (idx == 0)
                        fail(file, line, std::string(kKindName[k]) +
                                             " index 0 in a face (OBJ indices start at 1)");
                    const long long have = static_cast<long long>(s.counts[k]);
                    if (idx < 0 && -idx > have)
                        fail(file, line,
                             std::string(kKindName[k]) + " index " + std::to_string(idx) +
                                 " out of range (" + std::to_string(have) + " " + kKindName[k] +
                                 (have == 1 ? "" : "s") + " defined before this line)");
                    if (idx > have) s.forward_refs.push_back({line, k, idx});
                }
                ++corners;  // at most half a line's bytes, far below 2^32
            }
            if (corners < 3)
                fail(file, line,
                     "face has " + std::to_string(corners) +
                         (corners == 1 ? " vertex" : " vertices") + ", needs at least 3");
            s.face_corners.push_back(corners);
            s.corner_total += corners;
            s.face_material.push_back(usemtl);
            face_group.push_back(group);
        } else if (kw == "g" || kw == "group") {
            std::string name;
            std::string_view tok;
            while (t.next(tok)) name += (name.empty() ? "" : " ") + std::string(tok);
            auto [it, fresh] = group_ids.try_emplace(name, uint32_t(group_names.size()));
            if (fresh) {
                group_names.push_back(name);
                group_material.push_back(-1);
            }
            group = it->second;
        } else if (kw == "usemtl") {
            const std::string_view name = t.remainder();
            if (name.empty()) return;  // tinyobjloader ignores it too
            usemtl = material_id(name, line);
            group_material[group] = usemtl;
        }
        // Everything else (mtllib, o, s, l, p, vp, curves...) needs no check here.
    });

    for (const ForwardRef& r : s.forward_refs) {
        const size_t have = s.counts[r.kind];
        if (r.index > static_cast<long long>(have))
            fail(file, r.line,
                 std::string(kKindName[r.kind]) + " index " + std::to_string(r.index) +
                     " out of range (the file has " + std::to_string(have) + " " +
                     (have == 1 ? std::string(kKindName[r.kind]) : plural(kKindName[r.kind])) + ")");
    }
    for (size_t f = 0; f < s.face_material.size(); ++f)
        if (s.face_material[f] < 0) s.face_material[f] = group_material[face_group[f]];
    return s;
}

std::optional<Problem> scan_mtl(std::string_view text,
                                std::vector<std::pair<std::string, unsigned>>& out) {
    std::optional<Problem> problem;
    for_each_line(text, [&](size_t line, std::string_view l) {
        if (problem) return;
        Tokens t{l};
        std::string_view kw;
        if (!t.next(kw) || kw[0] == '#') return;
        auto numbers = [&](size_t count) {
            std::string_view tok;
            size_t n = 0;
            while (t.next(tok) && tok[0] != '#') {
                double d;
                if (parse_real(tok, d) != NumberResult::Ok) {
                    problem = Problem{line, "'" + printable(kw) + "' value '" + printable(tok) +
                                                "' is not a finite number"};
                    return false;
                }
                ++n;
            }
            if (n != count) {
                problem = Problem{line, "'" + printable(kw) + "' needs " + std::to_string(count) +
                                            (count == 1 ? " number" : " numbers") + ", found " +
                                            std::to_string(n)};
                return false;
            }
            return true;
        };
        unsigned key = 0;
        if (kw == "newmtl") {
            const std::string_view name = t.remainder();
            if (name.empty()) {
                problem = Problem{line, "newmtl without a name"};
                return;
            }
            out.emplace_back(std::string(name), 0u);
            return;
        }
        if (kw == "Ka") key = kKa;
        else if (kw == "Kd") key = kKd;
        else if (kw == "Ks") key = kKs;
        else if (kw == "Ke") key = kKe;
        if (key) {
            if (numbers(3) && !out.empty()) out.back().second |= key;
            return;
        }
        if (kw == "Ns") {
            if (numbers(1) && !out.empty()) out.back().second |= kNs;
        } else if (kw == "d" || kw == "Tr" || kw == "Ni" || kw == "illum") {
            numbers(1);
        }
        // Texture maps and the rest do not affect fixed-function lighting.
    });
    if (!problem && out.empty()) problem = Problem{0, "no newmtl: the file defines no material"};
    return problem;
}

}  // namespace gt::obj_check
