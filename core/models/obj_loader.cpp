// obj_loader.cpp: Wavefront OBJ and MTL loading with tinyobjloader, behind a strict pre-scan.
//
// tinyobjloader reads numbers and indices leniently: "nan" or "abc" become 0, index 0 or an
// out-of-range index is stored as is, and it never says on which line. So the whole file is
// first checked here, line by line in linear time (binary bytes, over-long lines, numbers,
// index ranges, face sizes), and only a file that passes is handed to tinyobjloader's callback
// parser, whose vertices and faces are then turned into a Mesh:
//   * polygons are fan-triangulated (linear in the number of corners, so a face with tens of
//     thousands of vertices costs no more than as many triangles);
//   * faces without normals get smoothed vertex normals: faces sharing an edge are smoothed
//     together unless their normals differ by the crease angle (90 degrees, as the classic GLM
//     reader used) or more, where the vertex is split, so a cube gets 24 vertices with facet
//     normals while an octahedron stays smooth;
//   * triangles are grouped by material; a face with no usemtl in effect takes the material
//     its group ("g" or the old "group" keyword) was last given, the GLM reader's rule that the
//     classic al.obj relies on (its usemtl lines all come at the end of the file).
// Every error is one line, "FILE:LINE: problem" (or "FILE: problem" when no line applies). A
// missing or malformed MTL file is only a warning: the model loads with groups that carry no
// material of their own.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <numbers>
#include <optional>
#include <streambuf>
#include <string_view>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/models/mesh.h"

namespace gt {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxLineBytes = size_t(1) << 20;        // a longer line is not an OBJ line
constexpr uintmax_t kMaxObjBytes = uintmax_t(1) << 30;   // indices are 32-bit anyway
constexpr uintmax_t kMaxMtlBytes = uintmax_t(64) << 20;
constexpr double kCreaseDegrees = 90;
constexpr size_t kMaxMaterialWarnings = 8;

// Text for a one-line message: control bytes become '?', long strings are cut.
std::string printable(std::string_view s, size_t max = 60) {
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

struct Problem {
    size_t line = 0;
    std::string what;
};

// Reads a whole regular file; the outcome is the text or a problem (no line).
std::optional<std::string> read_text(const std::string& path, uintmax_t limit,
                                     std::string& problem) {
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
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (static_cast<uintmax_t>(in.gcount()) != size) {
        problem = "cannot read the whole file";
        return std::nullopt;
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

// Calls f(line_number, line) for every line (without its line end).
template <class F>
void for_each_line(std::string_view text, F&& f) {
    size_t line = 1, pos = 0;
    const size_t n = text.size();
    while (pos < n) {
        size_t end = pos;
        while (end < n && text[end] != '\n' && text[end] != '\r') ++end;
        f(line, text.substr(pos, end - pos));
        if (end < n && text[end] == '\r' && end + 1 < n && text[end + 1] == '\n') ++end;
        pos = end + 1;
        ++line;
    }
}

// Whitespace-separated tokens (spaces and tabs, as tinyobjloader splits).
struct Tokens {
    std::string_view rest;
    bool next(std::string_view& tok) {
        const size_t n = rest.size();
        size_t b = 0;
        while (b < n && (rest[b] == ' ' || rest[b] == '\t')) ++b;
        if (b == n) {
            rest = {};
            return false;
        }
        size_t e = b;
        while (e < n && rest[e] != ' ' && rest[e] != '\t') ++e;
        tok = rest.substr(b, e - b);
        rest = rest.substr(e);
        return true;
    }
    // The rest of the line, trimmed (names may contain spaces).
    std::string_view remainder() const {
        const size_t b = rest.find_first_not_of(" \t");
        if (b == std::string_view::npos) return {};
        const size_t e = rest.find_last_not_of(" \t");
        return rest.substr(b, e - b + 1);
    }
};

enum class NumberResult { Ok, NotANumber, NotFinite };

// A real number as tinyobjloader will read it, which must also fit a float (it stores floats).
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

// ---- OBJ pre-scan ---------------------------------------------------------------------------

struct ForwardRef {
    size_t line;
    int kind;  // 0 vertex, 1 texture coordinate, 2 normal
    long long index;
};

struct ObjScan {
    size_t counts[3] = {0, 0, 0};           // v, vt, vn lines
    std::vector<uint32_t> face_corners;     // corners per face, in file order
    std::vector<int32_t> face_material;     // index into material_names, or -1
    std::vector<std::string> material_names;
    std::vector<size_t> material_first_line;  // where each name is first used
    std::vector<ForwardRef> forward_refs;   // positive indices past what was defined so far
    size_t corner_total = 0;
};

constexpr const char* kKindName[3] = {"vertex", "texture coordinate", "normal"};

ObjScan scan_obj(const std::string& file, std::string_view text) {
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

// ---- MTL ------------------------------------------------------------------------------------

enum MtlKey : unsigned { kKa = 1, kKd = 2, kKs = 4, kKe = 8, kNs = 16 };

// Checks an MTL text; returns per newmtl (in order) its trimmed name and which keys it set.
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

// A read-only istream over a buffer, to hand text to tinyobjloader without a copy.
struct ViewBuf : std::streambuf {
    explicit ViewBuf(std::string_view s) {
        char* p = const_cast<char*>(s.data());  // never written: the get area only
        setg(p, p, p + s.size());
    }
};

float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }

// Loads each mtllib file tinyobjloader asks for, relative to the OBJ's directory.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(fs::path dir, std::map<std::string, Material>& materials,
              std::vector<std::string>& warnings)
        : dir_(std::move(dir)), materials_(materials), warnings_(warnings) {}

    bool any_failed() const { return failed_; }

    bool operator()(const std::string& mat_id, std::vector<tinyobj::material_t>* mats,
                    std::map<std::string, int>* mat_map, std::string* warn,
                    std::string* err) override {
        // An empty name (doubled spaces on the mtllib line) is nothing to load, not a failure.
        if (Tokens{mat_id}.remainder().empty()) return false;
        const fs::path p = fs::path(mat_id).is_absolute() ? fs::path(mat_id) : dir_ / mat_id;
        const std::string shown = printable(p.string(), 200);
        auto warn_user = [&](size_t line, const std::string& what) {
            warnings_.push_back(where(shown, line) + ": warning: " + what);
            failed_ = true;
            return false;
        };
        std::string problem;
        std::optional<std::string> text = read_text(p.string(), kMaxMtlBytes, problem);
        if (!text) return warn_user(0, problem + "; using the panel's material");
        if (auto bad = check_bytes(*text))
            return warn_user(bad->line, bad->what + "; materials ignored");
        std::vector<std::pair<std::string, unsigned>> defs;
        if (auto bad = scan_mtl(*text, defs))
            return warn_user(bad->line, bad->what + "; materials ignored");

        ViewBuf buf(*text);
        std::istream in(&buf);
        const size_t first = mats->size();
        tinyobj::LoadMtl(mat_map, mats, &in, warn, err);
        const size_t added = mats->size() - first;
        for (size_t i = 0; i < added; ++i) {
            const tinyobj::material_t& tm = (*mats)[first + i];
            // Pair by order with the pre-scan, which trimmed the names the way usemtl is read.
            const bool paired = added == defs.size();
            const std::string name =
                paired ? defs[i].first : std::string(Tokens{tm.name}.remainder());
            const unsigned keys = paired ? defs[i].second : (kKa | kKd | kKs | kKe | kNs);
            if (name.empty() || materials_.count(name)) continue;  // first definition wins
            Material m;  // GL's defaults for whatever the MTL leaves out
            for (int k = 0; k < 3; ++k) {
                if (keys & kKa) m.ambient[k] = tm.ambient[k];
                if (keys & kKd) m.diffuse[k] = tm.diffuse[k];
                if (keys & kKs) m.specular[k] = tm.specular[k];
                if (keys & kKe) m.emission[k] = tm.emission[k];
            }
            // GL takes a lit vertex's alpha from the diffuse colour.
            m.diffuse[3] = clamp01(tm.dissolve);
            // Wavefront's Ns runs 0..1000, GL_SHININESS 0..128.
            if (keys & kNs) m.shininess = std::clamp(tm.shininess * 128.0f / 1000.0f, 0.0f, 128.0f);
            materials_.emplace(name, m);
        }
        return added > 0;
    }

private:
    fs::path dir_;
    std::map<std::string, Material>& materials_;
    std::vector<std::string>& warnings_;
    bool failed_ = false;
};

// ---- tinyobjloader pass -----------------------------------------------------------------------

struct Collected {
    const ObjScan* scan = nullptr;
    std::vector<float> v, vn;
    std::vector<uint32_t> corner_v;  // 0-based position index per corner
    std::vector<int32_t> corner_n;   // 0-based normal index, or -1
    size_t face = 0;
    bool mismatch = false;
};

void on_vertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
               tinyobj::real_t) {
    auto& c = *static_cast<Collected*>(user);
    c.v.insert(c.v.end(), {x, y, z});
}

void on_normal(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z) {
    auto& c = *static_cast<Collected*>(user);
    c.vn.insert(c.vn.end(), {x, y, z});
}

void on_face(void* user, tinyobj::index_t* idx, int n) {
    auto& c = *static_cast<Collected*>(user);
    if (c.mismatch || c.face >= c.scan->face_corners.size()) {
        c.mismatch = true;
        return;
    }
    // tinyobjloader reads a trailing "# comment" as more corners; the pre-scan knows how many
    // corners the face really has.
    const uint32_t expected = c.scan->face_corners[c.face++];
    if (n < 0 || uint32_t(n) < expected) {
        c.mismatch = true;
        return;
    }
    const long long nv = static_cast<long long>(c.v.size() / 3);
    const long long nn = static_cast<long long>(c.vn.size() / 3);
    for (uint32_t k = 0; k < expected; ++k) {
        // Raw OBJ indices: positive from 1, negative relative to what is defined so far.
        const long long vi =
            idx[k].vertex_index > 0 ? idx[k].vertex_index - 1 : nv + idx[k].vertex_index;
        long long ni = -1;
        if (idx[k].normal_index > 0) ni = idx[k].normal_index - 1;
        if (idx[k].normal_index < 0) ni = nn + idx[k].normal_index;
        if (vi < 0 || ni < -1) c.mismatch = true;
        c.corner_v.push_back(static_cast<uint32_t>(std::max(vi, 0LL)));
        c.corner_n.push_back(static_cast<int32_t>(std::max(ni, -1LL)));
    }
}

// ---- building the mesh ------------------------------------------------------------------------

glm::dvec3 position(const Collected& c, uint32_t i) {
    return {c.v[3 * size_t(i)], c.v[3 * size_t(i) + 1], c.v[3 * size_t(i) + 2]};
}

Mesh build(const std::string& file, const ObjScan& scan, const Collected& c,
           const std::map<std::string, Material>& materials) {
    const size_t nf = scan.face_corners.size();
    const size_t nv = c.v.size() / 3;
    const size_t ncorners = c.corner_v.size();
    std::vector<size_t> face_start(nf + 1, 0);
    for (size_t f = 0; f < nf; ++f) face_start[f + 1] = face_start[f] + scan.face_corners[f];

    // Newell's normal: area-weighted and robust for any planar-ish polygon.
    std::vector<glm::dvec3> facet(nf);
    std::vector<uint8_t> needs_normals(nf, 0);
    for (size_t f = 0; f < nf; ++f) {
        glm::dvec3 n(0);
        const size_t b = face_start[f], e = face_start[f + 1];
        for (size_t k = b; k < e; ++k) {
            const glm::dvec3 p = position(c, c.corner_v[k]);
            const glm::dvec3 q = position(c, c.corner_v[k + 1 < e ? k + 1 : b]);
            n += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
                            (p.x - q.x) * (p.y + q.y));
        }
        facet[f] = n;
        for (size_t k = b; k < e; ++k) {
            const int32_t ni = c.corner_n[k];
            if (ni < 0) {
                needs_normals[f] = 1;
                break;
            }
            const float* q = &c.vn[3 * size_t(ni)];
            if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] == 0) {  // a zero normal is no normal
                needs_normals[f] = 1;
                break;
            }
        }
    }

    Mesh m;
    std::vector<uint32_t> corner_vertex(ncorners, 0);
    auto add_vertex = [&](uint32_t p, glm::dvec3 n) {
        const double len = glm::length(n);
        n = len > 0 && std::isfinite(len) ? n / len : glm::dvec3(0, 0, 1);
        m.positions.insert(m.positions.end(),
                           {c.v[3 * size_t(p)], c.v[3 * size_t(p) + 1], c.v[3 * size_t(p) + 2]});
        m.normals.insert(m.normals.end(), {float(n.x), float(n.y), float(n.z)});
        return uint32_t(m.normals.size() / 3 - 1);
    };

    // Corners with their own normals: one vertex per distinct (position, normal) pair.
    {
        std::unordered_map<uint64_t, uint32_t> seen;
        for (size_t f = 0; f < nf; ++f) {
            if (needs_normals[f]) continue;
            for (size_t k = face_start[f]; k < face_start[f + 1]; ++k) {
                const uint64_t key = (uint64_t(c.corner_v[k]) << 32) | uint32_t(c.corner_n[k]);
                auto [it, fresh] = seen.try_emplace(key, 0);
                if (fresh) {
                    const float* q = &c.vn[3 * size_t(c.corner_n[k])];
                    it->second = add_vertex(c.corner_v[k], glm::dvec3(q[0], q[1], q[2]));
                }
                corner_vertex[k] = it->second;
            }
        }
    }

    // Corners without: around each position, faces that share an edge are smoothed together
    // when their facet normals differ by less than the crease angle (union-find over those
    // edges); each resulting fan gets one vertex with the area-weighted mean of its faces'
    // normals, so a crease edge splits the vertex and a smooth fan shares it. Incident corners
    // come from a counting sort by position and each position's edges are sorted locally, so
    // the cost is O(corners log valence) even for a vertex shared by thousands of faces.
    {
        std::vector<uint32_t> start(nv + 1, 0);
        for (size_t f = 0; f < nf; ++f)
            if (needs_normals[f])
                for (size_t k = face_start[f]; k < face_start[f + 1]; ++k)
                    ++start[c.corner_v[k] + 1];
        for (size_t i = 0; i < nv; ++i) start[i + 1] += start[i];
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        std::vector<std::pair<uint32_t, uint32_t>> incident(start[nv]);  // (corner, face)
        for (size_t f = 0; f < nf; ++f)
            if (needs_normals[f])
                for (size_t k = face_start[f]; k < face_start[f + 1]; ++k)
                    incident[fill[c.corner_v[k]]++] = {uint32_t(k), uint32_t(f)};

        // Normals closer than this (plus a hair for rounding) are smooth: exactly 90 degrees,
        // a cube's edge, is a crease.
        const double cos_crease = std::cos(kCreaseDegrees * std::numbers::pi / 180) + 1e-5;
        std::vector<glm::dvec3> unit(nf);
        for (size_t f = 0; f < nf; ++f) {
            const double len = glm::length(facet[f]);
            unit[f] = len > 0 ? facet[f] / len : glm::dvec3(0);
        }
        std::vector<std::pair<uint32_t, uint32_t>> edges;  // (other end, local corner)
        std::vector<uint32_t> parent, fan_vertex;
        std::vector<glm::dvec3> fan_sum;
        auto find = [&](uint32_t x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        for (uint32_t p = 0; p < nv; ++p) {
            const uint32_t b = start[p], d = start[p + 1] - b;
            if (d == 0) continue;
            edges.clear();
            parent.resize(d);
            for (uint32_t i = 0; i < d; ++i) {
                parent[i] = i;
                const auto [k, f] = incident[b + i];
                const size_t fb = face_start[f], fe = face_start[f + 1];
                const size_t prev = k == fb ? fe - 1 : k - 1, next = k + 1 == fe ? fb : k + 1;
                edges.emplace_back(c.corner_v[prev], i);
                edges.emplace_back(c.corner_v[next], i);
            }
            std::sort(edges.begin(), edges.end());
            for (size_t e = 0; e < edges.size();) {
                size_t e2 = e + 1;
                while (e2 < edges.size() && edges[e2].first == edges[e].first) ++e2;
                // Corners meeting along the edge (p, q): a manifold edge has two.
                for (size_t x = e + 1; x < e2; ++x) {
                    const uint32_t i = edges[e].second, j = edges[x].second;
                    const double dot =
                        glm::dot(unit[incident[b + i].second], unit[incident[b + j].second]);
                    if (dot > cos_crease) parent[find(i)] = find(j);
                }
                e = e2;
            }
            fan_sum.assign(d, glm::dvec3(0));
            fan_vertex.assign(d, UINT32_MAX);
            for (uint32_t i = 0; i < d; ++i) fan_sum[find(i)] += facet[incident[b + i].second];
            for (uint32_t i = 0; i < d; ++i) {
                const uint32_t r = find(i);
                if (fan_vertex[r] == UINT32_MAX) {
                    // Opposite faces can cancel out; this face's own normal is then the answer,
                    // and a degenerate face's corner gets (0, 0, 1) from add_vertex.
                    const glm::dvec3& sum = fan_sum[r];
                    fan_vertex[r] =
                        add_vertex(p, glm::length(sum) > 0 ? sum : facet[incident[b + i].second]);
                }
                corner_vertex[incident[b + i].first] = fan_vertex[r];
            }
        }
    }

    // Fan triangulation, bucketed by material in order of first use.
    const size_t nmat = scan.material_names.size();
    std::vector<uint32_t> tri_count(nmat + 1, 0);
    auto usable = [&](size_t k0, size_t k1, size_t k2) {
        return c.corner_v[k0] != c.corner_v[k1] && c.corner_v[k1] != c.corner_v[k2] &&
               c.corner_v[k2] != c.corner_v[k0];
    };
    std::vector<int64_t> first_use(nmat + 1, -1);
    for (size_t f = 0; f < nf; ++f) {
        const size_t key = size_t(scan.face_material[f] + 1);
        const size_t b = face_start[f];
        for (size_t k = b + 1; k + 1 < face_start[f + 1]; ++k)
            if (usable(b, k, k + 1)) ++tri_count[key];
        if (first_use[key] < 0 && tri_count[key] > 0) first_use[key] = int64_t(f);
    }
    std::vector<size_t> order;
    for (size_t key = 0; key <= nmat; ++key)
        if (tri_count[key] > 0) order.push_back(key);
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return first_use[a] < first_use[b]; });

    std::vector<uint32_t> offset(nmat + 1, 0);
    uint32_t total = 0;
    for (size_t key : order) {
        MeshGroup g;
        g.first_index = 3 * total;
        g.index_count = 3 * tri_count[key];
        if (key > 0) {
            g.material_name = scan.material_names[key - 1];
            if (auto it = materials.find(g.material_name); it != materials.end())
                g.material = it->second;
        }
        m.groups.push_back(g);
        offset[key] = 3 * total;
        total += tri_count[key];
    }
    if (total == 0)
        fail(file, 0, "no usable faces (all " + std::to_string(nf) + " faces are degenerate)");
    m.indices.resize(3 * size_t(total));
    for (size_t f = 0; f < nf; ++f) {
        const size_t key = size_t(scan.face_material[f] + 1);
        const size_t b = face_start[f];
        for (size_t k = b + 1; k + 1 < face_start[f + 1]; ++k) {
            if (!usable(b, k, k + 1)) continue;
            uint32_t* out = &m.indices[offset[key]];
            out[0] = corner_vertex[b];
            out[1] = corner_vertex[k];
            out[2] = corner_vertex[k + 1];
            offset[key] += 3;
        }
    }
    return m;
}

}  // namespace

Mesh load_obj_model(const std::string& path) {
    const std::string file = printable(path, 300);
    std::string problem;
    std::optional<std::string> text = read_text(path, kMaxObjBytes, problem);
    if (!text) {
        if (problem == "is a directory, not a file") problem = "is a directory, not an OBJ file";
        fail(file, 0, problem);
    }
    if (text->empty()) fail(file, 0, "empty file");
    if (auto bad = check_bytes(*text)) fail(file, bad->line, bad->what);

    const ObjScan scan = scan_obj(file, *text);
    if (scan.face_corners.empty())
        fail(file, 0, "no faces (" + std::to_string(scan.counts[0]) + " vertices, 0 faces)");

    Mesh mesh;
    std::map<std::string, Material> materials;
    MtlReader reader(fs::path(path).parent_path(), materials, mesh.warnings);

    Collected c;
    c.scan = &scan;
    c.v.reserve(3 * scan.counts[0]);
    c.vn.reserve(3 * scan.counts[2]);
    c.corner_v.reserve(scan.corner_total);
    c.corner_n.reserve(scan.corner_total);
    tinyobj::callback_t cb;
    cb.vertex_cb = on_vertex;
    cb.normal_cb = on_normal;
    cb.index_cb = on_face;
    ViewBuf buf(*text);
    std::istream in(&buf);
    std::string warn, err;
    tinyobj::LoadObjWithCallback(in, cb, &c, &reader, &warn, &err);
    // The pre-scan and tinyobjloader must have seen the same file.
    if (c.mismatch || c.face != scan.face_corners.size() || c.v.size() != 3 * scan.counts[0] ||
        c.vn.size() != 3 * scan.counts[2])
        fail(file, 0,
             "could not be read consistently (an OBJ construct this loader does not support)");
    for (size_t k = 0; k < c.corner_v.size(); ++k)
        if (c.corner_v[k] >= scan.counts[0] ||
            (c.corner_n[k] >= 0 && size_t(c.corner_n[k]) >= scan.counts[2]))
            fail(file, 0, "could not be read consistently (index out of range after parsing)");

    Mesh built = build(file, scan, c, materials);
    built.warnings = std::move(mesh.warnings);

    // Names used but defined nowhere; when an MTL file failed its own warning says it all.
    if (!reader.any_failed()) {
        size_t missing = 0;
        for (size_t i = 0; i < scan.material_names.size(); ++i) {
            if (materials.count(scan.material_names[i])) continue;
            if (++missing <= kMaxMaterialWarnings)
                built.warnings.push_back(
                    where(file, scan.material_first_line[i]) + ": warning: material '" +
                    printable(scan.material_names[i]) +
                    "' is not defined in any MTL file; using the panel's material");
        }
        if (missing > kMaxMaterialWarnings)
            built.warnings.push_back(
                file + ": warning: " + std::to_string(missing - kMaxMaterialWarnings) +
                " more undefined materials");
    }
    unitize(built);
    return built;
}

}  // namespace gt
