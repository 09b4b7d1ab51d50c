// state_json.cpp: reading and writing the state file through the parameter table.
//
// nlohmann::json parses; a small SAX handler builds the document and notes the line of every
// field, so an error can say "state.json:12: lights[0].spot_cutoff: ...".
#include "core/state/state_json.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "core/state/json_document.h"
#include "core/state/state_json_parts.h"
#include "core/state/params.h"
#include "core/shader/glsl_source.h"
#include "core/shader/shader_starts.h"
#include "core/image/image.h"
#include "core/code/printer.h"

namespace gt {

using json = nlohmann::json;

namespace {

// ---- writing -------------------------------------------------------------------------------

// The shortest decimal that reads back to exactly v, whether read as float or as double, and
// without an exponent where a person would not write one: 60, not 6e+01 (state files are for
// editing). snprintf rather than std::to_chars: the web build's libc++ has no float to_chars.
std::string json_number(float v) {
    if (v == 0) return "0";
    const auto reads_back = [v](const char* text) {
        return std::strtof(text, nullptr) == v && static_cast<float>(std::strtod(text, nullptr)) == v;
    };
    char sci[64];
    int digits = 1;  // significant digits: the fewest that read back (9 always do for a float)
    for (; digits < 9; ++digits) {
        std::snprintf(sci, sizeof sci, "%.*e", digits - 1, static_cast<double>(v));
        if (reads_back(sci)) break;
    }
    std::snprintf(sci, sizeof sci, "%.*e", digits - 1, static_cast<double>(v));
    const char* e = std::strchr(sci, 'e');
    const int exponent = std::atoi(e + 1);  // of the rounded digits
    if (exponent < -5 || exponent >= 15) {
        char g[64];  // far from 1: %g's form (1e-07, 3.4e+38) is the readable one
        std::snprintf(g, sizeof g, "%.*g", digits, static_cast<double>(v));
        return g;
    }
    // The same digits, the same value, without the exponent: d.ddd x 10^exponent.
    std::string d;
    for (const char* c = sci; c < e; ++c)
        if (*c >= '0' && *c <= '9') d += *c;
    std::string out = v < 0 ? "-" : "";
    if (exponent < 0) {
        out += "0." + std::string(static_cast<size_t>(-exponent - 1), '0') + d;
    } else {
        const size_t whole = static_cast<size_t>(exponent) + 1;
        if (d.size() < whole) d.append(whole - d.size(), '0');
        out += d.substr(0, whole);
        if (d.size() > whole) out += "." + d.substr(whole);
    }
    return out;
}

void set_at_path(json& root, const std::string& path, json value) {
    json* node = &root;
    std::stringstream ss(path);
    std::string part;
    std::vector<std::string> parts;
    while (std::getline(ss, part, '.')) parts.push_back(part);
    for (size_t i = 0; i < parts.size(); ++i) {
        std::string name = parts[i];
        int index = -1;
        if (auto b = name.find('['); b != std::string::npos) {
            index = std::stoi(name.substr(b + 1));
            name = name.substr(0, b);
        }
        json& child = (*node)[name];
        json* target = &child;
        if (index >= 0) {
            if (!child.is_array()) child = json::array();
            while (static_cast<int>(child.size()) <= index) child.push_back(json::object());
            target = &child[static_cast<size_t>(index)];
        }
        if (i + 1 == parts.size())
            *target = std::move(value);
        else
            node = target;
    }
}

void write_value(std::string& out, const json& v, int depth) {
    const std::string pad(static_cast<size_t>(depth) * 2, ' ');
    if (v.is_object() && v.empty()) {
        out += "{}";  // a state equal to its base, a light unchanged
    } else if (v.is_object()) {
        out += "{\n";
        size_t i = 0;
        for (auto it = v.begin(); it != v.end(); ++it, ++i) {
            out += pad + "  " + json(it.key()).dump() + ": ";
            write_value(out, it.value(), depth + 1);
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += pad + "}";
    } else if (v.is_array()) {
        const bool flat = std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_primitive(); });
        if (flat) {
            out += "[";
            for (size_t i = 0; i < v.size(); ++i) {
                if (i) out += ", ";
                write_value(out, v[i], depth + 1);
            }
            out += "]";
        } else {
            out += "[\n";
            for (size_t i = 0; i < v.size(); ++i) {
                out += pad + "  ";
                write_value(out, v[i], depth + 1);
                out += i + 1 < v.size() ? ",\n" : "\n";
            }
            out += pad + "]";
        }
    } else if (v.is_number_float()) {
        out += json_number(v.get<float>());
    } else {
        out += v.dump();
    }
}

// ---- reading -------------------------------------------------------------------------------

// An input iterator that counts how far the parser has read, so SAX events know their line.
struct CountingIterator {
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;
    const char* p = nullptr;
    size_t* consumed = nullptr;
    reference operator*() const { return *p; }
    CountingIterator& operator++() {
        ++p;
        ++*consumed;
        return *this;
    }
    CountingIterator operator++(int) {
        CountingIterator t = *this;
        ++*this;
        return t;
    }
    bool operator==(const CountingIterator& o) const { return p == o.p; }
    bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

// Builds the document and records each field's path and the byte offset where it was read.
struct LocatingSax {
    json root;
    std::vector<json*> stack;
    std::vector<std::string> paths;  // path of each open container
    std::string pending_key;
    std::map<std::string, size_t> where;
    const size_t* consumed = nullptr;
    size_t error_pos = 0;
    std::string error_text;

    std::string child_path(const json& parent) const {
        const std::string& base = paths.back();
        if (parent.is_array()) return base + "[" + std::to_string(parent.size()) + "]";
        return base.empty() ? pending_key : base + "." + pending_key;
    }
    json* put(json v) {
        if (stack.empty()) {
            root = std::move(v);
            return &root;
        }
        json& parent = *stack.back();
        const std::string path = child_path(parent);
        where.emplace(path, *consumed);
        if (parent.is_array()) {
            parent.push_back(std::move(v));
            return &parent.back();
        }
        json& slot = parent[pending_key];
        slot = std::move(v);
        return &slot;
    }
    bool open(json v) {
        // Checked as each container opens, before it is built: a hostile file of 50 000 nested
        // brackets stops at the 33rd level, having read no further.
        if (stack.size() >= static_cast<size_t>(kMaxStateNesting)) {
            error_pos = *consumed;
            error_text = "arrays and objects nested more than " + std::to_string(kMaxStateNesting) +
                         " deep; legal: at most " + std::to_string(kMaxStateNesting) + " levels";
            return false;
        }
        const std::string path = stack.empty() ? "" : child_path(*stack.back());
        json* node = put(std::move(v));
        stack.push_back(node);
        paths.push_back(path);
        return true;
    }
    bool close() {
        stack.pop_back();
        paths.pop_back();
        return true;
    }

    bool null() { return put(nullptr), true; }
    bool boolean(bool v) { return put(v), true; }
    bool number_integer(json::number_integer_t v) { return put(v), true; }
    bool number_unsigned(json::number_unsigned_t v) { return put(v), true; }
    bool number_float(json::number_float_t v, const std::string&) { return put(v), true; }
    bool string(std::string& v) { return put(v), true; }
    bool binary(json::binary_t& v) { return put(json::binary(v)), true; }
    bool start_object(std::size_t) { return open(json::object()); }
    bool key(std::string& k) {
        if (stack.back()->contains(k)) {
            error_pos = *consumed;
            error_text = "field " + (paths.back().empty() ? k : paths.back() + "." + k) +
                         " appears twice";
            return false;
        }
        pending_key = k;
        return true;
    }
    bool end_object() { return close(); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_array() { return close(); }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
        error_pos = position;
        error_text = ex.what();
        // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
        if (auto c = error_text.find("syntax error"); c != std::string::npos)
            error_text = error_text.substr(c);
        else if (auto d = error_text.find("] "); d != std::string::npos)
            error_text = error_text.substr(d + 2);
        return false;
    }
};

using state_json_parts::Located;

std::string describe(const json& v) {
    std::string s = v.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

std::set<std::string> container_paths() {
    std::set<std::string> out{""};
    for (const auto& p : param_table()) {
        for (size_t i = 0; i < p.path.size(); ++i)
            if (p.path[i] == '.') out.insert(p.path.substr(0, i));
    }
    return out;
}

void apply_leaf(Scene& s, const ParamDesc& p, const json& v, const Located& loc) {
    const std::string& path = p.path;
    auto number = [&](const json& e, const std::string& where_path) {
        if (!e.is_number())
            loc.fail(path, "expected a number, got " + describe(e) + "; legal: " + p.range_text());
        const double d = e.get<double>();
        const float f = static_cast<float>(d);
        if (!std::isfinite(d) || !p.in_range(f))
            loc.fail(path, describe(e) + (where_path.empty() ? "" : " (" + where_path + ")") +
                               " is out of range; legal: " + p.range_text());
        return f;
    };
    switch (p.kind) {
    case ParamKind::Float: {
        float* dst = p.floats(s);
        if (p.count == 1) {
            dst[0] = number(v, "");
            return;
        }
        if (!v.is_array() || static_cast<int>(v.size()) != p.count)
            loc.fail(path, "expected an array of " + std::to_string(p.count) + " numbers, got " +
                               describe(v));
        float tmp[4];
        for (int c = 0; c < p.count; ++c) tmp[c] = number(v[static_cast<size_t>(c)], "element " + std::to_string(c));
        std::copy(tmp, tmp + p.count, dst);
        return;
    }
    case ParamKind::Bool:
        if (!v.is_boolean()) loc.fail(path, "expected true or false, got " + describe(v));
        *p.flag(s) = v.get<bool>();
        return;
    case ParamKind::Int: {
        if (!v.is_number_integer())
            loc.fail(path, "expected a whole number, got " + describe(v) + "; legal: " + p.range_text());
        const auto i = v.get<long long>();
        if (i < p.min || i > p.max)
            loc.fail(path, describe(v) + " is out of range; legal: " + p.range_text());
        p.set_int(s, static_cast<int>(i));
        return;
    }
    case ParamKind::Choice: {
        if (v.is_string()) {
            const auto& names = p.choices;
            auto it = std::find(names.begin(), names.end(), v.get<std::string>());
            if (it != names.end()) {
                p.set_int(s, static_cast<int>(it - names.begin()));
                return;
            }
        }
        loc.fail(path, describe(v) + " is not allowed; legal: " + p.range_text());
    }
    case ParamKind::String:
        if (!v.is_string() || (v.get<std::string>().empty() && !p.optional_text))
            loc.fail(path, "expected a non-empty string, got " + describe(v) + "; legal: " + p.range_text());
        *p.text(s) = v.get<std::string>();
        return;
    }
}

void apply_node(Scene& s, const json& node, const std::string& path, const Located& loc,
                const std::set<std::string>& containers) {
    if (path == "tutor") return;  // chose the defaults before anything else was read
    if (const ParamDesc* p = find_param(path)) {
        apply_leaf(s, *p, node, loc);
        return;
    }
    if (path == "lights") {
        if (!node.is_array())
            loc.fail(path, "expected an array of up to " + std::to_string(kMaxLights) + " lights");
        if (node.size() > kMaxLights)
            loc.fail(path, std::to_string(node.size()) + " lights given; OpenGL has " +
                               std::to_string(kMaxLights) + " (GL_LIGHT0..GL_LIGHT7)");
        for (size_t i = 0; i < node.size(); ++i)
            apply_node(s, node[i], "lights[" + std::to_string(i) + "]", loc, containers);
        return;
    }
    if (!containers.count(path)) loc.fail(path, "unknown field");
    if (!node.is_object()) loc.fail(path, "expected an object, got " + describe(node));
    for (auto it = node.begin(); it != node.end(); ++it)
        apply_node(s, it.value(), path.empty() ? it.key() : path + "." + it.key(), loc, containers);
}

void validate_scene(Scene& s, const Located& loc) {
    // A student's shader is hostile text: refused here, before any driver sees it, with the
    // stage's line ("field shader.fragment: line 3: #extension is not allowed ...").
    for (const ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment}) {
        const std::string& src = stage == ShaderStage::Vertex ? s.shader.vertex : s.shader.fragment;
        if (src.empty()) continue;
        if (auto d = check_glsl(src, stage))
            loc.fail(std::string("shader.") + stage_name(stage),
                     (d->line > 0 ? "line " + std::to_string(d->line) + ": " : std::string()) + d->message);
    }
    complete_student_shader(s.shader);
    if (s.camera.znear >= s.camera.zfar)
        loc.fail("camera.far", "must be greater than camera.near (" + json_number(s.camera.znear) + ")");
    if (s.camera.eye == s.camera.center)
        loc.fail("camera.center", "must differ from camera.eye, or there is no viewing direction");
}

}  // namespace

std::string scene_to_json(const Scene& scene) {
    Scene& s = const_cast<Scene&>(scene);  // accessors are non-const; nothing is written
    json root = json::object();
    root["tutor"] = tutor_name(s.tutor);
    for (const auto& p : param_table()) {
        if (p.path == "tutor") continue;
        json v;
        switch (p.kind) {
        case ParamKind::Float:
            if (p.count == 1) {
                v = *p.floats(s);
            } else {
                v = json::array();
                for (int c = 0; c < p.count; ++c) v.push_back(p.floats(s)[c]);
            }
            break;
        case ParamKind::Bool: v = *p.flag(s); break;
        case ParamKind::Int: v = p.get_int(s); break;
        case ParamKind::Choice: v = p.choices[static_cast<size_t>(p.get_int(s))]; break;
        case ParamKind::String:
            if (p.optional_text && p.text(s)->empty()) continue;  // no student shader: no field
            v = *p.text(s);
            break;
        }
        set_at_path(root, p.path, std::move(v));
    }
    std::string out;
    write_value(out, root, 0);
    return out + "\n";
}

namespace {

// The members of `to` that differ from `from`: objects field by field, the lights one by one
// ({} for a light that is the same, none after the last that differs), anything else whole.
json diff_node(const json& from, const json& to) {
    json out = json::object();
    for (auto it = to.begin(); it != to.end(); ++it) {
        const std::string& k = it.key();
        if (from.contains(k) && from[k] == *it) continue;
        if (from.contains(k) && from[k].is_object() && it->is_object()) {
            out[k] = diff_node(from[k], *it);
        } else if (k == "lights" && from.contains(k) && from[k].is_array() && it->is_array()) {
            json lights = json::array();
            size_t last = 0;
            for (size_t i = 0; i < it->size(); ++i) {
                const json d = i < from[k].size() ? diff_node(from[k][i], (*it)[i]) : (*it)[i];
                lights.push_back(d);
                if (!d.empty()) last = i + 1;
            }
            lights.erase(lights.begin() + static_cast<long>(last), lights.end());
            out[k] = std::move(lights);
        } else {
            out[k] = *it;
        }
    }
    // A field `from` has and `to` leaves out: a student shader's stage, which is then empty.
    for (auto it = from.begin(); it != from.end(); ++it) {
        if (to.contains(it.key())) continue;
        if (it->is_string()) out[it.key()] = "";
        if (it->is_object()) out[it.key()] = diff_node(*it, json::object());
    }
    return out;
}

}  // namespace

std::string scene_diff_json(const Scene& base, const Scene& s) {
    std::string out;
    write_value(out, state_json_parts::scene_diff(base, s), 0);
    return out + "\n";
}

namespace {

json parse_located(const std::string& text, const std::string& source, std::map<std::string, size_t>& where) {
    if (text.size() > kMaxStateFileBytes)
        throw StateError(source + ": " + std::to_string(text.size()) +
                         " bytes is too large for a state or session file; legal: at most " +
                         std::to_string(kMaxStateFileBytes) + " bytes");
    size_t consumed = 0;
    LocatingSax sax;
    sax.consumed = &consumed;
    CountingIterator first{text.data(), &consumed}, last{text.data() + text.size(), &consumed};
    const bool ok = json::sax_parse(first, last, &sax, json::input_format_t::json, true, true);
    where = std::move(sax.where);
    if (!ok) {
        Located loc{text, source, where, ""};
        const int line = loc.line_at(sax.error_pos > 0 ? sax.error_pos - 1 : 0);
        throw StateError(source + ":" + std::to_string(line) + ": " +
                         (sax.error_text.empty() ? "malformed JSON" : sax.error_text));
    }
    return std::move(sax.root);
}

Scene scene_from_node(const json& root, const Located& loc, Tutor fallback_tutor) {
    if (!root.is_object()) loc.fail("", "expected a JSON object with the state's fields, got " + describe(root));
    Tutor tutor = fallback_tutor;
    if (root.contains("tutor")) {
        const json& t = root["tutor"];
        if (!t.is_string() || !parse_tutor(t.get<std::string>(), tutor))
            loc.fail("tutor", describe(t) + " is not a tutor; legal: one of lightmaterial, lightposition");
    }
    Scene s = default_scene(tutor);
    static const std::set<std::string> containers = container_paths();
    apply_node(s, root, "", loc, containers);
    validate_scene(s, loc);
    return s;
}

}  // namespace

Scene scene_from_json(const std::string& text, const std::string& source, Tutor fallback_tutor) {
    std::map<std::string, size_t> where;
    const json root = parse_located(text, source, where);
    Located loc{text, source, where, ""};
    if (!root.is_object())
        throw StateError(source + ":1: expected a JSON object with the state's fields, got " + describe(root));
    return scene_from_node(root, loc, fallback_tutor);
}


std::string read_text_file(const std::string& path, size_t max_bytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw std::runtime_error(path + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory, not a file");
    auto too_big = [&](const std::string& size) {
        return std::runtime_error(path + ": " + size + " bytes is too large; legal: at most " +
                                  std::to_string(max_bytes) + " bytes");
    };
    if (static_cast<size_t>(st.st_size) > max_bytes) throw too_big(std::to_string(st.st_size));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": " + std::strerror(errno));
    // At most one byte past the limit: a file that grew since stat(), or one with no size (a
    // pipe, /dev/zero), is refused without being read to its end.
    std::string data;
    char chunk[1 << 16];
    while (in && data.size() <= max_bytes) {
        in.read(chunk, static_cast<std::streamsize>(std::min(sizeof chunk, max_bytes + 1 - data.size())));
        data.append(chunk, static_cast<size_t>(in.gcount()));
    }
    if (in.bad()) throw std::runtime_error(path + ": read error");
    if (data.size() > max_bytes) throw too_big("more than " + std::to_string(max_bytes));
    return data;
}

Scene load_scene_file(const std::string& path, Tutor fallback_tutor) {
    std::string text;
    try {
        text = read_text_file(path, kMaxStateFileBytes);
    } catch (const std::runtime_error& e) {
        throw StateError(e.what());
    }
    return scene_from_json(text, path, fallback_tutor);
}

// ---- for the session file (core/state/state_json_parts.h) -------------------------------------

namespace state_json_parts {

std::string describe_value(const json& v) { return describe(v); }
std::string write_json(const json& v) {
    std::string out;
    write_value(out, v, 0);
    return out;
}
json parse_with_lines(const std::string& text, const std::string& source, std::map<std::string, size_t>& where) {
    return parse_located(text, source, where);
}
Scene scene_at(const json& node, const Located& loc, Tutor fallback_tutor) { return scene_from_node(node, loc, fallback_tutor); }
json scene_diff(const Scene& base, const Scene& s) {
    json d = diff_node(json::parse(scene_to_json(base)), json::parse(scene_to_json(s)));
    d.erase("tutor");
    return d;
}

}  // namespace state_json_parts

}  // namespace gt

// ---- documents that hold states (core/state/json_document.h; the rest in json_document.cpp) ---

namespace gt {

JsonDocument parse_json_document(std::string text, std::string source) {
    JsonDocument doc;
    doc.text = std::move(text);
    doc.source = std::move(source);
    doc.root = parse_located(doc.text, doc.source, doc.where);
    return doc;
}

Scene scene_from_document(const JsonDocument& doc, const json& node, const std::string& path,
                          const Scene& base, StateBase kind) {
    const Located loc{doc.text, doc.source, doc.where, path.empty() ? "" : path + "."};
    if (!node.is_object()) loc.fail("", "expected a JSON object with the state's fields, got " + describe(node));
    Scene s = base;
    if (node.contains("tutor")) {
        const json& t = node["tutor"];
        Tutor tutor;
        if (!t.is_string() || !parse_tutor(t.get<std::string>(), tutor))
            loc.fail("tutor", describe(t) + " is not a tutor; legal: one of lightmaterial, lightposition");
        if (tutor != base.tutor) {
            if (kind == StateBase::OverTutorDefaults) s = default_scene(tutor);
            else s.tutor = tutor;  // nothing else taken from that tutor's defaults
        }
    }
    static const std::set<std::string> containers = container_paths();
    apply_node(s, node, "", loc, containers);
    validate_scene(s, loc);
    return s;
}

}  // namespace gt
