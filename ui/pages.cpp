// pages.cpp: selecting each page's calls from the command list.
#include "pages.h"

#include <GL/gl.h>

#include <algorithm>

namespace gt::ui {

const char* page_title(Page p) {
    switch (p) {
    case Page::Material: return "Material";
    case Page::LightModel: return "Light model";
    case Page::Spotlight: return "Spotlight and attenuation";
    case Page::Position: return "Light position";
    }
    return "";
}

std::vector<Page> tutor_pages(Tutor t) {
    if (t == Tutor::LightMaterial) return {Page::Material, Page::LightModel, Page::Spotlight};
    return {Page::Position};
}

void append_code(CodeText& dst, const CodeText& src, const char* separator) {
    if (!dst.text.empty() && !src.text.empty()) {
        for (const char* c = separator; *c; ++c)
            if (*c == '\n') dst.line_call.push_back(-1);
        dst.text += separator;
    }
    const size_t offset = dst.text.size();
    dst.text += src.text;
    for (NumberSpan sp : src.spans) {
        sp.begin += offset;
        sp.end += offset;
        dst.spans.push_back(std::move(sp));
    }
    dst.line_call.insert(dst.line_call.end(), src.line_call.begin(), src.line_call.end());
}

namespace {

bool is_light0(const GlCall& c, GLenum pname) {
    return (c.fn == GlFn::Lightfv || c.fn == GlFn::Lightf) && c.target == GL_LIGHT0 &&
           c.pname == pname;
}

// The calls of `all` matching each pname in turn, in that order, all put in one section so that
// the printer declares them as one block (the position runs after gluLookAt, the colours before
// it; a lightmaterial page shows neither gluLookAt nor the order, only the values).
std::vector<GlCall> light0_calls(const std::vector<GlCall>& all, std::initializer_list<GLenum> pnames) {
    std::vector<GlCall> out;
    for (GLenum pn : pnames)
        for (const GlCall& c : all)
            if (is_light0(c, pn)) {
                out.push_back(c);
                out.back().section = GlSection::Lighting;
            }
    return out;
}

std::vector<GlCall> matching(const std::vector<GlCall>& all, bool (*pred)(const GlCall&)) {
    std::vector<GlCall> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out), pred);
    return out;
}

PrintOptions page_print_options() {
    PrintOptions po;
    po.show_setup = false;
    po.show_projection = false;
    return po;
}

}  // namespace

CodeText page_code(const Scene& s, Page page, const Viewport& screen_view) {
    const std::vector<GlCall> all = Renderer::screen_calls(s, screen_view);
    const PrintOptions po = page_print_options();
    if (page == Page::Position) {
        // The viewing transform and the light position, in the order they execute: the lesson
        // of lightposition is that this order decides where the light is.
        return print_code(matching(all, [](const GlCall& c) { return c.section == GlSection::View; }), po);
    }
    CodeText code = print_code(light0_calls(all, {GL_POSITION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR}), po);
    std::vector<GlCall> own;
    switch (page) {
    case Page::Material:
        own = matching(all, [](const GlCall& c) {
            return (c.fn == GlFn::Materialfv || c.fn == GlFn::Materialf) && c.target == GL_FRONT;
        });
        break;
    case Page::LightModel:
        own = matching(all, [](const GlCall& c) {
            return c.fn == GlFn::LightModelfv || c.fn == GlFn::LightModeli;
        });
        break;
    case Page::Spotlight:
        own = light0_calls(all, {GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF,
                                 GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                 GL_QUADRATIC_ATTENUATION});
        break;
    case Page::Position: break;
    }
    append_code(code, print_code(own, po));
    return code;
}

}  // namespace gt::ui
