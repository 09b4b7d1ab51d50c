// param_lock.cpp: copying free components between scenes, row by row of the parameter table.
#include "core/state/param_lock.h"

namespace gt {

int param_components(const ParamDesc& p) { return p.kind == ParamKind::Float ? p.count : 1; }

namespace {

// Copies component c of row p from `from` into `to`.
void copy_component(Scene& to, const Scene& from, const ParamDesc& p, int c) {
    Scene& src = const_cast<Scene&>(from);  // the accessors are non-const; nothing is written
    switch (p.kind) {
    case ParamKind::Float: p.floats(to)[c] = p.floats(src)[c]; break;
    case ParamKind::Bool: *p.flag(to) = *p.flag(src); break;
    case ParamKind::Int:
    case ParamKind::Choice: p.set_int(to, p.get_int(from)); break;
    case ParamKind::String: *p.text(to) = *p.text(src); break;
    }
}

bool component_equal(const Scene& a, const Scene& b, const ParamDesc& p, int c) {
    Scene& sa = const_cast<Scene&>(a);
    Scene& sb = const_cast<Scene&>(b);
    switch (p.kind) {
    case ParamKind::Float: return p.floats(sa)[c] == p.floats(sb)[c];
    case ParamKind::Bool: return *p.flag(sa) == *p.flag(sb);
    case ParamKind::Int:
    case ParamKind::Choice: return p.get_int(a) == p.get_int(b);
    case ParamKind::String: return *p.text(sa) == *p.text(sb);
    }
    return true;
}

}  // namespace

Scene merge_free(const Scene& base, const Scene& from, const MayChange& may_change) {
    Scene out = base;
    for (const auto& p : param_table())
        for (int c = 0; c < param_components(p); ++c)
            if (!may_change || may_change(p, c)) copy_component(out, from, p, c);
    return out;
}

std::string first_locked_difference(const Scene& a, const Scene& b, const MayChange& may_change) {
    if (!may_change) return "";
    for (const auto& p : param_table())
        for (int c = 0; c < param_components(p); ++c)
            if (!component_equal(a, b, p, c) && !may_change(p, c))
                return param_components(p) > 1 ? p.path + "[" + std::to_string(c) + "]" : p.path;
    return "";
}

}  // namespace gt
