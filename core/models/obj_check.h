// obj_check.h: the strict pre-scan behind the OBJ loader (core/models/obj_loader.cpp). It reads
// a file whole and checks it line by line in linear time (binary bytes, over-long lines,
// numbers, index ranges, face sizes; an MTL file's keys and numbers) before tinyobjloader, which
// reads leniently and never names a line, is given it. Internal to core/models.
#pragma once

#include "core/jobs/progress.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gt::obj_check {

constexpr size_t kMaxLineBytes = size_t(1) << 20;        // a longer line is not an OBJ line
constexpr uintmax_t kMaxObjBytes = uintmax_t(1) << 30;   // indices are 32-bit anyway
constexpr uintmax_t kMaxMtlBytes = uintmax_t(64) << 20;

// Text for a one-line message: control bytes become '?', long strings are cut.
std::string printable(std::string_view s, size_t max = 60);
std::string where(const std::string& file, size_t line);  // "FILE:LINE" or "FILE"
// Throws ModelError("FILE:LINE: what").
[[noreturn]] void fail(const std::string& file, size_t line, const std::string& what);

struct Problem {
    size_t line = 0;
    std::string what;
};

// Reads a whole regular file; the outcome is the text or a problem (no line).
// `span` is told the share read so far and checked every few megabytes (a cancel throws
// gt::Cancelled).
std::optional<std::string> read_text(const std::string& path, uintmax_t limit, std::string& problem,
                                     const ProgressSpan& span = ProgressSpan(nullptr, 0, 0));
// Byte-level check: no NUL or other control bytes (tab and line ends aside), no line longer
// than kMaxLineBytes. Lines end at \n, \r\n or a lone \r, as tinyobjloader counts them.
std::optional<Problem> check_bytes(std::string_view text);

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
NumberResult parse_real(std::string_view tok, double& out);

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

// Checks the OBJ text; throws ModelError naming the line of the first problem.
// `span`: the share scanned, reported and checked every 65536 lines.
ObjScan scan_obj(const std::string& file, std::string_view text,
                 const ProgressSpan& span = ProgressSpan(nullptr, 0, 0));

enum MtlKey : unsigned { kKa = 1, kKd = 2, kKs = 4, kKe = 8, kNs = 16 };
// Checks an MTL text; returns per newmtl (in order) its trimmed name and which keys it set.
std::optional<Problem> scan_mtl(std::string_view text, std::vector<std::pair<std::string, unsigned>>& out);

}  // namespace gt::obj_check
