// edit.cpp: reading parameters for the panels.
#include "edit.h"

namespace gt::ui {

float param_value(const Scene& s, const ParamDesc& p, int component) {
    switch (p.kind) {
    case ParamKind::Float: return p.floats_of(s)[component];
    case ParamKind::Bool: return *p.flag(const_cast<Scene&>(s)) ? 1.0f : 0.0f;  // read only
    case ParamKind::Int:
    case ParamKind::Choice: return static_cast<float>(p.get_int(s));
    case ParamKind::String: break;
    }
    return 0;
}

bool is_colour(const ParamDesc& p) {
    return p.kind == ParamKind::Float && p.count == 4 && p.min == 0 && p.max == 1;
}

}  // namespace gt::ui
